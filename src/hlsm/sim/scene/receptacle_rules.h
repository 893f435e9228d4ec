#pragma once
// The receptacle rules AI2-THOR enforces when ALFRED puts an object (forceAction set):
// object-specific receptacles, containers that must be open, physical fit; and the type
// groups the simulator's semantics use.

#include <string_view>

namespace hlsm {

// Whether the type rule lets `object_type` go into `receptacle_type`: the object-specific
// receptacles (CoffeeMachine: Mug; StoveBurner: Kettle, Pan, Pot; Toaster: BreadSliced)
// accept only their types, every other receptacle any type (fit is checked separately).
bool receptacle_accepts(std::string_view receptacle_type, std::string_view object_type);

// CoffeeMachine, StoveBurner, Toaster: receptacles with an attach point for given types.
bool is_specific_receptacle(std::string_view receptacle_type);

// Receptacles whose contents sit inside rather than on top (placement and visibility).
bool is_container_type(std::string_view receptacle_type);

// The basins of sinks and bathtubs (SinkBasin, BathtubBasin): what is put in lies on
// their bottom.
bool is_basin_type(std::string_view type);

// Furniture whose top is a surface things stand on (counters, tables, desks, shelves,
// dressers, TV stands, carts, ottomans): drawn as slabs, calibrated to what stands on them.
bool is_surface_type(std::string_view type);

// Containers whose closed doors or lids hide what is inside (a closed Toilet lid or Laptop
// hides nothing).
bool hides_contents(std::string_view receptacle_type);

// Containers that must be open to put something in them.
bool must_be_open_to_put(std::string_view receptacle_type);

// Slices a sliceable type falls into (0 if not sliceable).
int slice_count(std::string_view object_type);

}  // namespace hlsm
