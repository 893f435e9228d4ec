#include "hlsm/mapping/subgoal.h"

#include "hlsm/core/ontology.h"

namespace hlsm {

namespace {

constexpr std::array<std::string_view, kNumSubgoalTypes> kNames = {
    "Open", "Close", "Pickup", "Put", "ToggleOn", "ToggleOff", "Slice", "Stop", "Explore"};

constexpr std::array<std::pair<SubgoalType, ActionType>, 7> kInteractions = {{
    {SubgoalType::kOpen, ActionType::kOpenObject},
    {SubgoalType::kClose, ActionType::kCloseObject},
    {SubgoalType::kPickup, ActionType::kPickupObject},
    {SubgoalType::kPut, ActionType::kPutObject},
    {SubgoalType::kToggleOn, ActionType::kToggleObjectOn},
    {SubgoalType::kToggleOff, ActionType::kToggleObjectOff},
    {SubgoalType::kSlice, ActionType::kSliceObject},
}};

}  // namespace

std::string_view subgoal_type_name(SubgoalType type) {
  return kNames[static_cast<int>(type)];
}

std::string Subgoal::describe() const {
  std::string s(subgoal_type_name(type));
  if (argument_class >= 0) {
    s += " ";
    s += class_name(argument_class);
  }
  return s;
}

std::optional<ActionType> interaction_action(SubgoalType type) {
  for (const auto& [subgoal, action] : kInteractions) {
    if (subgoal == type) {
      return action;
    }
  }
  return std::nullopt;
}

std::optional<SubgoalType> subgoal_type_of(ActionType action) {
  for (const auto& [subgoal, a] : kInteractions) {
    if (a == action) {
      return subgoal;
    }
  }
  return std::nullopt;
}

}  // namespace hlsm
