#pragma once
// ALFRED's goal conditions (env/tasks.py; docs/data.md) on a snapshot of world
// state, with ALFRED's exact semantics: candidates are objects whose objectId *contains*
// the target name and whose property (receptacle / pickupable / toggleable) is true, so
// Pen matches Pencil, Pot matches Potato, Knife matches ButterKnife, Box matches TissueBox.

#include <set>
#include <string>
#include <vector>

#include "hlsm/alfred/task_type.h"
#include "hlsm/alfred/trajectory.h"

namespace hlsm {

// One object as the goal checks see it (a subset of AI2-THOR's object metadata).
struct WorldObject {
  std::string object_id;
  std::string object_type;
  bool pickupable = false;
  bool receptacle = false;
  bool toggleable = false;
  bool openable = false;
  bool sliceable = false;
  bool is_toggled = false;
  bool is_open = false;
  bool is_sliced = false;
  bool visible = false;
  std::vector<std::string> receptacle_object_ids;  // contents
  std::vector<std::string> parent_receptacles;     // objectIds of the receptacles holding it
};

struct WorldSnapshot {
  std::vector<WorldObject> objects;
  std::vector<std::string> inventory;  // objectIds held, in ALFRED's order
  std::set<std::string> heated;        // objectIds in the environment's heated set
  std::set<std::string> cooled;
  std::set<std::string> cleaned;
};

// The targets of a task (BaseTask.get_targets): "X" becomes "XSliced" when sliced.
struct GoalTargets {
  std::string object;
  std::string parent;
  std::string toggle;
  std::string mrecep;
  bool sliced = false;

  static GoalTargets from(const PddlParams& params);
};

struct GoalProgress {
  int met = 0;
  int total = 0;

  bool satisfied() const { return met == total; }
  double ratio() const { return total > 0 ? static_cast<double>(met) / total : 0.0; }
};

// (conditions met, conditions total) as ALFRED's goal_conditions_met computes them.
GoalProgress goal_conditions_met(TaskType type, const GoalTargets& targets,
                                 const WorldSnapshot& state);

// The total number of conditions of a task, which does not depend on the state.
int goal_condition_count(TaskType type, bool object_sliced);

}  // namespace hlsm
