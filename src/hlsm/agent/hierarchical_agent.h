#pragma once
// HLSM's top-level loop (paper §4; docs/agent.md): every step the map is updated
// from the new observation (the current subgoal's argument gets the depth slack); Init
// turns around once; then the high level gives subgoals, each run by an InteractSkill until
// it passes or fails. A failed subgoal is dropped and the high level plans again; a Stop
// subgoal ends the episode. When a skill finishes, the high level is asked again within the
// same step. The episode's limits (horizon, failed actions) belong to the caller.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hlsm/core/random.h"
#include "hlsm/env/observation.h"
#include "hlsm/highlevel/high_level_controller.h"
#include "hlsm/lowlevel/interact_skill.h"
#include "hlsm/lowlevel/value_iteration_planner.h"
#include "hlsm/mapping/pose_tracker.h"
#include "hlsm/mapping/subgoal_history.h"
#include "hlsm/mapping/voxel_map.h"
#include "hlsm/perception/perception.h"

namespace hlsm {

class HierarchicalAgent {
 public:
  // Subgoals that may finish without an action in one step before the agent gives up (a
  // high level that keeps proposing what cannot even start).
  static constexpr int kMaxSubgoalsPerStep = 8;

  HierarchicalAgent(Perception* perception, const InteractionPoseModel* pose_model);

  // A new episode with its high level (owned by the caller) and seed.
  void reset(HighLevelController* high_level, std::uint64_t seed);
  // The action for `observation`, which reports the outcome of the previous action; Stop
  // (ActionType::kStop) ends the episode.
  Action act(const Observation& observation);

  // For evaluation and reports.
  const VoxelMap& map() const { return *map_; }
  const PoseTracker& pose() const { return pose_; }
  const ValueIterationPlanner& planner() const { return planner_; }
  const std::vector<Cell>& path() const { return path_; }  // cell after every step
  const Percept& percept() const { return percept_; }
  // What the agent is doing: "Init", "Explore Apple", "GoFor Fridge", ...
  std::string activity() const;
  bool exploring() const;
  // The last failed subgoal's reason, and whether the agent stopped because it was stuck.
  SkillFailure last_failure() const { return last_failure_; }
  const std::string& last_failure_detail() const { return last_failure_detail_; }
  bool gave_up() const { return gave_up_; }
  int subgoals_done() const { return subgoals_done_; }
  // The subgoals that passed, in order: type and argument class.
  const std::vector<std::pair<SubgoalType, int>>& passed_subgoals() const { return passed_; }
  int subgoals_failed() const { return subgoals_failed_; }
  const std::vector<std::string>& log() const { return log_; }  // one line per subgoal

 private:
  void observe(const Observation& observation);
  std::optional<Action> next_action(const Observation& observation);

  Perception* perception_;
  const InteractionPoseModel* pose_model_;
  HighLevelController* high_level_ = nullptr;
  Rng rng_;
  std::unique_ptr<VoxelMap> map_;
  std::vector<float> affordances_;
  PoseTracker pose_;
  Inventory inventory_;
  SubgoalHistory history_;
  NavigationMemory memory_;
  ValueIterationPlanner planner_;
  TriedPoses tried_;
  Percept percept_;
  Percept previous_percept_;
  std::unique_ptr<Skill> init_;
  bool init_done_ = false;
  std::unique_ptr<InteractSkill> skill_;
  std::optional<Action> last_action_;
  std::vector<std::uint8_t> last_mask_;
  std::vector<Cell> path_;
  SkillFailure last_failure_ = SkillFailure::kNone;
  std::string last_failure_detail_;
  std::string last_subgoal_;
  bool gave_up_ = false;
  int subgoals_done_ = 0;
  int subgoals_failed_ = 0;
  std::vector<std::pair<SubgoalType, int>> passed_;
  std::vector<std::string> log_;
};

}  // namespace hlsm
