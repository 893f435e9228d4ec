#pragma once
// HLSM's low-level controller pi_L is a set of skills (paper §4.4; docs/agent.md),
// each a small state machine behind one interface: called once per agent step with what
// the agent knows now, it returns the next action, or says it has passed or failed. A skill
// that finishes returns without an action, so its parent can go on within the same step.

#include <array>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "hlsm/core/random.h"
#include "hlsm/env/action.h"
#include "hlsm/lowlevel/grid.h"
#include "hlsm/lowlevel/value_iteration_planner.h"
#include "hlsm/mapping/pose_tracker.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm {

enum class SkillStatus { kRunning, kPassed, kFailed };

// Why a skill failed, for the evaluation's failure categories.
enum class SkillFailure { kNone, kTargetNotFound, kNavigation, kInteraction };

struct SkillStep {
  SkillStatus status = SkillStatus::kRunning;
  Action action;  // when running
  SkillFailure failure = SkillFailure::kNone;
  std::string detail;  // why it failed

  static SkillStep run(Action a) { return {SkillStatus::kRunning, std::move(a), {}, {}}; }
  static SkillStep pass() { return {SkillStatus::kPassed, {}, {}, {}}; }
  static SkillStep fail(SkillFailure f, std::string why) {
    return {SkillStatus::kFailed, {}, f, std::move(why)};
  }
  bool running() const { return status == SkillStatus::kRunning; }
};

// What the agent has learnt about moving, kept for the whole episode: "bumper" cells (the
// targets of MoveAheads that failed) are obstacles, and moves that failed from a cell are
// penalised there (GoTo's move penalty, docs/agent.md).
class NavigationMemory {
 public:
  // After each MoveAhead from `from` along `heading`.
  void record_move(const Cell& from, int heading, bool success);
  bool is_bumper(const Cell& c) const { return bumpers_.count(c) != 0; }
  const std::set<Cell>& bumpers() const { return bumpers_; }
  // Headings whose move already failed from `c`; forgotten once 3 have failed there, so
  // the agent is never left without a move.
  std::array<bool, 4> failed_from(const Cell& c) const;

 private:
  std::set<Cell> bumpers_;
  std::map<Cell, std::array<bool, 4>> failed_;
};

// What a skill sees at each step.
struct SkillContext {
  const VoxelMap* map = nullptr;
  const std::vector<float>* affordances = nullptr;  // 7 x 61 x 61, VoxelMap::affordances
  const Percept* percept = nullptr;                 // the current frame's
  const PoseTracker* pose = nullptr;
  const NavigationMemory* memory = nullptr;
  bool last_action_success = true;
  std::string last_action_error;
  Rng* rng = nullptr;
  ValueIterationPlanner* planner = nullptr;  // shared, so its last values can be shown

  Cell agent() const { return agent_cell(*pose); }
  // The obstacle grid the planner uses: the obstacle channel and bumpers, never the
  // agent's own cell (the planner itself treats cells beyond the grid as obstacles).
  std::vector<float> obstacles() const;
  // 1 where no voxel of the column has been observed.
  std::vector<float> unobserved() const;
};

class Skill {
 public:
  virtual ~Skill() = default;
  virtual SkillStep act(const SkillContext& context) = 0;
  virtual std::string name() const = 0;
};

// Runs `child` if it is set and still running: returns its step (action or finish) and
// clears it once finished.
SkillStep run_child(std::unique_ptr<Skill>* child, const SkillContext& context);

}  // namespace hlsm
