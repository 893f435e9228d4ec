#pragma once
// The cells an agent can stand on that ALFRED's layout misses. The layout's reachable
// positions leave out a ring of cells along some walls and beside some furniture (13% of
// the cells train's experts stand on); the agent's footprint, tested against the boxes of
// the objects on the floor, decides those cells as AI2-THOR's reachability does. The
// constants are fitted on train's expert cells alone.

#include <array>
#include <set>
#include <vector>

#include "hlsm/sim/assets/scene_builder.h"

namespace hlsm {

// A cell beside the layout (sharing a side or a corner with one of its cells) is navigable
// where its centre lies kFloorMargin inside the floor's box and kAgentClearance from every
// obstacle's footprint. Obstacles are the objects (not the floor, nothing pickupable, no
// window or shower curtain, which hang over the floor's edge) whose height overlaps the
// agent's body, kBodyBottom to kBodyTop above the floor, and whose footprint holds no layout
// cell (an L-shaped counter's box covers floor the agent stands on). Footprints are the
// horizontal hulls of the objects' boxes. On train this recovers 0.86 of the expert cells
// the layout misses (0.81 by sides alone, for 14% more added cells).
inline constexpr double kAgentClearance = 0.22;
inline constexpr double kFloorMargin = 0.25;
inline constexpr double kBodyBottom = 0.05;
inline constexpr double kBodyTop = 1.8;

// The cells (x / 0.25, z / 0.25) the rule adds to `layout`; none without a floor object.
std::set<std::array<int, 2>> geometric_cells(const std::vector<MetadataObject>& metadata,
                                             const std::set<std::array<int, 2>>& layout);

}  // namespace hlsm
