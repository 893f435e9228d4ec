#pragma once
// GoTo's planner (hlsm_reference.md §4): fixed value iteration on the 61x61 grid, not a
// learned network. Five actions (a step along each heading, and Stop); a step reaches the
// intended cell with probability 0.92 and each other cell of the 3x3 neighbourhood with
// 0.01. Obstacles are terminal with reward -0.9; Stop earns 0.001 + the goal reward of its
// cell; a step in unobserved space costs 0.02. gamma 0.99, 122 iterations.

#include <array>
#include <vector>

#include "hlsm/lowlevel/grid.h"

namespace hlsm {

// The planner's actions: index = heading in quarter turns (grid.h), then Stop.
enum class GridAction { kPlusX, kPlusY, kMinusX, kMinusY, kStop };
inline constexpr int kNumGridActions = 5;

struct NavigationProblem {
  std::vector<float> obstacle;    // [x][y] in [0, 1]: 1 = obstacle (bumpers included)
  std::vector<float> goal;        // [x][y] reward for stopping in the cell
  std::vector<float> unobserved;  // [x][y] 1 where the floor has not been seen
};

class ValueIterationPlanner {
 public:
  static constexpr int kIterations = 122;
  static constexpr float kGamma = 0.99f;
  static constexpr float kObstacleReward = -0.9f;
  static constexpr float kStopReward = 0.001f;
  static constexpr float kGoalReward = 1.0f;
  static constexpr float kUnobservedStepReward = -0.02f;
  static constexpr float kIntendedProbability = 0.92f;
  static constexpr float kNeighbourProbability = 0.01f;
  // Q of a move that already failed from the agent's cell.
  static constexpr float kFailedActionPenalty = -10.0f;

  // Runs value iteration; throws std::invalid_argument if a map is not 61x61.
  void plan(const NavigationProblem& problem);

  const std::vector<float>& values() const { return values_; }  // [x][y], after plan
  float value(const Cell& c) const { return values_[cell_index(c)]; }
  float q(const Cell& c, GridAction a) const;
  // The best action at `c`; moves marked in `failed` (by heading) get kFailedActionPenalty.
  GridAction best_action(const Cell& c, const std::array<bool, 4>& failed = {}) const;

 private:
  NavigationProblem problem_;
  std::vector<float> values_;
};

}  // namespace hlsm
