#pragma once
// GoTo's planner: fixed value iteration on the 61x61 grid, not a learned network. Five
// actions (a step along each heading, and Stop); a step reaches the intended cell with
// probability 0.92 and each other cell of the 3x3 neighbourhood with 0.01. Obstacles are
// terminal with reward -0.9; Stop earns 0.001 + the goal reward of its cell; a step in
// unobserved space costs 0.02. gamma 0.99, 122 iterations.
//
// As in the original (valtsblukis/hlsm, lgp/models/alfred/handcoded_skills/go_to.py):
// Jacobi sweeps from V = 0; Stop is terminal everywhere and also pays the obstacle reward
// in an obstacle cell, so a goal-less obstacle cell is worth 0.001 - 0.9 = -0.899; the
// unobserved cost is that of the cell the step starts from. Our choices: an obstacle value
// o in (0, 1) blends linearly (a step from the cell is the obstacle outcome with weight o
// and a normal step with weight 1 - o), and cells outside the grid count as goal-less
// obstacles (the original's zero padding would make the border worth 0).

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
  // Added to the Q of a move that already failed from the agent's cell (as the original
  // does), which puts it below every unpenalised action while keeping their order.
  static constexpr float kFailedActionPenalty = -10.0f;

  // Runs value iteration; throws std::invalid_argument (naming the field) if a map is not
  // 61x61. Obstacle values are clamped to [0, 1].
  void plan(const NavigationProblem& problem);

  const std::vector<float>& values() const { return values_; }  // [x][y], after plan
  float value(const Cell& c) const { return values_[cell_index(c)]; }
  // Q after the last sweep (so value(c) is the max over a of q(c, a)); throws
  // std::logic_error before plan and std::out_of_range outside the grid.
  float q(const Cell& c, GridAction a) const;
  // The best action at `c`; moves marked in `failed` (by heading) get kFailedActionPenalty.
  // Ties go to the lowest GridAction (Stop last), like the original's argmax. The
  // original stops penalising once 3 moves have failed; that rule is the caller's.
  GridAction best_action(const Cell& c, const std::array<bool, 4>& failed = {}) const;

 private:
  // Per-cell constants of a sweep: a move's Q is move_bias_ + move_scale_ * E[V(next)].
  std::vector<float> stop_q_;
  std::vector<float> move_bias_;
  std::vector<float> move_scale_;
  // V on a 63x63 grid with a fixed border of outside cells: before the last sweep (q reads
  // it), and scratch for the sweeps.
  std::vector<float> padded_;
  std::vector<float> next_;
  std::vector<float> row_sums_;
  std::vector<float> values_;
};

}  // namespace hlsm
