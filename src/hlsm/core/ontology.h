#pragma once
// HLSM's 124-class segmentation ontology and its affordance class lists (docs/data.md):
// 14 structural classes, ALFRED's 108 interactive object types in ALFRED's order, the
// <InventoryObject> token (122) and Unknown (123).

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace hlsm {

inline constexpr int kNumStructuralClasses = 14;
inline constexpr int kNumObjectTypes = 108;
inline constexpr int kInventoryClass = 122;
inline constexpr int kUnknownClass = 123;
inline constexpr int kNumClasses = 124;

// Name of class `index` (0..123).
std::string_view class_name(int index);

// All 124 names, index order.
const std::array<std::string_view, kNumClasses>& class_names();

// The one lookup from an ALFRED/AI2-THOR type name to a class index. Slices map to the
// class of what was sliced ("AppleSliced" -> Apple), as a slice is an instance of that
// object in the segmentation. Any other name maps to Unknown (123), as in the original.
int class_index(std::string_view type_name);

// Like class_index, but returns nullopt instead of Unknown, for validation.
std::optional<int> find_class(std::string_view type_name);

// True for ALFRED's 108 interactive object types (gen/constants.OBJECTS), and for their
// "<Type>Sliced" forms when the type is sliceable.
bool is_alfred_object_type(std::string_view type_name);

// The type without a trailing "Sliced" ("AppleSliced" -> "Apple").
std::string_view unsliced_type(std::string_view type_name);

// True for every type the ontology names (structural classes such as Faucet included,
// the <InventoryObject> token and Unknown excluded), and for slices of sliceable types.
// Data that names any other type is rejected as unknown.
bool is_known_object_type(std::string_view type_name);

// A fixed, well-spread colour per class (golden-ratio hues; Unknown is black): the one
// palette of every segmentation and map picture.
std::array<std::uint8_t, 3> class_color(int cls);

// Affordance class lists (the original's definitions, docs/data.md), as class indices.
struct AffordanceClasses {
  std::vector<int> pickable;
  std::vector<int> receptacle;
  std::vector<int> togglable;
  std::vector<int> openable;
  std::vector<int> ground;
  // Obstacle semantics beyond occupancy: Wall, Door, Window.
  std::vector<int> obstacle;
};
const AffordanceClasses& affordance_classes();

}  // namespace hlsm
