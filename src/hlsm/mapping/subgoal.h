#pragma once
// A subgoal of HLSM's high level (paper §4.3): a type, an argument
// class and a 3D argument mask over the voxel map.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hlsm/env/action.h"

namespace hlsm {

// HLSM's 9 subgoal types.
enum class SubgoalType {
  kOpen,
  kClose,
  kPickup,
  kPut,
  kToggleOn,
  kToggleOff,
  kSlice,
  kStop,
  kExplore,
};
inline constexpr int kNumSubgoalTypes = 9;
std::string_view subgoal_type_name(SubgoalType type);

struct Subgoal {
  SubgoalType type = SubgoalType::kStop;
  int argument_class = -1;           // -1: no argument
  std::vector<float> argument_mask;  // 61x61x10 in VoxelMap::index order; empty: none yet

  // "Pickup Apple", "Stop".
  std::string describe() const;
};

// The interaction action of an interaction subgoal type (none for Stop and Explore), and
// the subgoal type of an interaction action.
std::optional<ActionType> interaction_action(SubgoalType type);
std::optional<SubgoalType> subgoal_type_of(ActionType action);

}  // namespace hlsm
