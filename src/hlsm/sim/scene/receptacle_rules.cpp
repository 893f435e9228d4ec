#include "hlsm/sim/scene/receptacle_rules.h"

#include <algorithm>
#include <array>
#include <utility>

namespace hlsm {

namespace {

// AI2-THOR's ObjectSpecificReceptacles: the only type restriction the environment enforces
// when ALFRED puts with forceAction (its placement-restriction table is skipped then).
// ALFRED's VAL_RECEPTACLE_OBJECTS is a planner rule and is not enforced by the environment.
struct Specific {
  std::string_view receptacle;
  std::array<std::string_view, 3> types;
};
constexpr std::array<Specific, 3> kSpecific = {{
    {"CoffeeMachine", {"Mug", "", ""}},
    {"StoveBurner", {"Kettle", "Pan", "Pot"}},
    {"Toaster", {"BreadSliced", "", ""}},
}};

// Receptacles whose trigger box holds objects inside rather than on a top surface.
constexpr std::array<std::string_view, 16> kContainers = {
    "Fridge",     "Cabinet",       "Drawer",    "Microwave",    "Box", "Safe",
    "GarbageCan", "LaundryHamper", "SinkBasin", "BathtubBasin", "Pot", "Pan",
    "Bowl",       "Cup",           "Mug",       "Toilet"};

// The largest slice index ALFRED's expert trajectories use for each type.
constexpr std::array<std::pair<std::string_view, int>, 6> kSlices = {
    {{"Apple", 2}, {"Bread", 8}, {"Lettuce", 7}, {"Potato", 8}, {"Tomato", 6}, {"Egg", 1}}};

}  // namespace

bool receptacle_accepts(std::string_view receptacle_type, std::string_view object_type) {
  for (const Specific& s : kSpecific) {
    if (s.receptacle == receptacle_type) {
      return std::find(s.types.begin(), s.types.end(), object_type) != s.types.end() &&
             !object_type.empty();
    }
  }
  return true;
}

bool is_specific_receptacle(std::string_view receptacle_type) {
  return std::any_of(kSpecific.begin(), kSpecific.end(),
                     [&](const Specific& s) { return s.receptacle == receptacle_type; });
}

bool is_container_type(std::string_view receptacle_type) {
  return std::find(kContainers.begin(), kContainers.end(), receptacle_type) != kContainers.end();
}

bool is_basin_type(std::string_view type) {
  return type == "SinkBasin" || type == "BathtubBasin";
}

bool is_surface_type(std::string_view type) {
  constexpr std::array<std::string_view, 10> kSurfaces = {
      "CounterTop", "DiningTable", "CoffeeTable", "SideTable", "Desk",
      "Shelf",      "TVStand",     "Dresser",     "Cart",      "Ottoman"};
  return std::find(kSurfaces.begin(), kSurfaces.end(), type) != kSurfaces.end();
}

bool hides_contents(std::string_view type) {
  return type == "Fridge" || type == "Cabinet" || type == "Drawer" || type == "Microwave" ||
         type == "Safe" || type == "Box" || type == "LaundryHamper";
}

bool must_be_open_to_put(std::string_view receptacle_type) {
  constexpr std::array<std::string_view, 6> kMustBeOpen = {"Drawer",    "Cabinet", "LaundryHamper",
                                                           "Microwave", "Fridge",  "Box"};
  return std::find(kMustBeOpen.begin(), kMustBeOpen.end(), receptacle_type) != kMustBeOpen.end();
}

int slice_count(std::string_view object_type) {
  for (const auto& [type, count] : kSlices) {
    if (type == object_type) {
      return count;
    }
  }
  return 0;
}

}  // namespace hlsm
