// GoTo's value iteration on hand-made grids: where it goes, and the rewards it is built from.

#include "hlsm/lowlevel/value_iteration_planner.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hlsm {
namespace {

using VIP = ValueIterationPlanner;

// An open, fully observed grid with no goal.
NavigationProblem open_grid() {
  NavigationProblem p;
  p.obstacle.assign(kGridCells, 0.0f);
  p.goal.assign(kGridCells, 0.0f);
  p.unobserved.assign(kGridCells, 0.0f);
  return p;
}

void set(std::vector<float>& map, int x, int y, float v) {
  map[cell_index(x, y)] = v;
}

Cell step(const Cell& c, GridAction a) {
  const int h = static_cast<int>(a);
  return {c.x + kHeadingDx[h], c.y + kHeadingDy[h]};
}

// Follows best_action from `start` until Stop (or `max_steps`); the cells visited.
std::vector<Cell> greedy_path(const VIP& planner, Cell start, int max_steps = 300) {
  std::vector<Cell> path = {start};
  for (int i = 0; i < max_steps; ++i) {
    const GridAction a = planner.best_action(path.back());
    if (a == GridAction::kStop) {
      break;
    }
    path.push_back(step(path.back(), a));
  }
  return path;
}

TEST(ValueIterationPlanner, OpenGridLeadsTowardTheGoalAndStopsThere) {
  NavigationProblem p = open_grid();
  const Cell goal{30, 30};
  set(p.goal, goal.x, goal.y, 1.0f);
  VIP planner;
  planner.plan(p);
  EXPECT_EQ(planner.best_action({20, 30}), GridAction::kPlusX);
  EXPECT_EQ(planner.best_action({40, 30}), GridAction::kMinusX);
  EXPECT_EQ(planner.best_action({30, 20}), GridAction::kPlusY);
  EXPECT_EQ(planner.best_action({30, 40}), GridAction::kMinusY);
  EXPECT_EQ(planner.best_action({29, 30}), GridAction::kPlusX);
  EXPECT_EQ(planner.best_action(goal), GridAction::kStop);
  // Stopping at the goal pays 0.001 + 1.0, and no move can beat it.
  EXPECT_FLOAT_EQ(planner.value(goal), VIP::kStopReward + VIP::kGoalReward);
  // Value falls off with distance along a row.
  for (int x = 31; x < kMapX; ++x) {
    EXPECT_LT(planner.value({x, 30}), planner.value({x - 1, 30})) << x;
  }
  // From a far corner the greedy path reaches the goal in the fewest (Manhattan) steps.
  const std::vector<Cell> path = greedy_path(planner, {2, 58});
  EXPECT_EQ(path.back(), goal);
  EXPECT_EQ(path.size(), 1u + 28u + 28u);
}

TEST(ValueIterationPlanner, BellmanBackupUsesTheDocumentedKernelAndRewards) {
  NavigationProblem p = open_grid();
  set(p.goal, 30, 30, 1.0f);
  VIP planner;
  planner.plan(p);
  // Next to the goal the values have converged, so one backup from values() reproduces q:
  // gamma * (0.92 V(goal) + 0.01 x the other eight cells of the 3x3 neighbourhood).
  const Cell c{29, 30};
  float others = 0.0f;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      if (dx != 1 || dy != 0) {
        others += planner.value({c.x + dx, c.y + dy});
      }
    }
  }
  const float expected = VIP::kGamma * (0.92f * planner.value({30, 30}) + 0.01f * others);
  EXPECT_NEAR(planner.q(c, GridAction::kPlusX), expected, 1e-5f);
  EXPECT_FLOAT_EQ(planner.q(c, GridAction::kStop), VIP::kStopReward);
  // V is the max over the last sweep's Q.
  for (const Cell cell : {Cell{29, 30}, Cell{10, 50}, Cell{0, 0}, Cell{60, 60}}) {
    float best = planner.q(cell, GridAction::kStop);
    for (int a = 0; a < 4; ++a) {
      best = std::max(best, planner.q(cell, static_cast<GridAction>(a)));
    }
    EXPECT_FLOAT_EQ(planner.value(cell), best);
  }
}

TEST(ValueIterationPlanner, ObstaclesAreTerminal) {
  NavigationProblem p = open_grid();
  set(p.goal, 30, 30, 1.0f);
  set(p.obstacle, 35, 30, 1.0f);
  VIP planner;
  planner.plan(p);
  // Every move from an obstacle ends with -0.9; Stop there pays 0.001 - 0.9.
  for (int a = 0; a < 4; ++a) {
    EXPECT_FLOAT_EQ(planner.q({35, 30}, static_cast<GridAction>(a)), VIP::kObstacleReward);
  }
  EXPECT_FLOAT_EQ(planner.value({35, 30}), VIP::kStopReward + VIP::kObstacleReward);
  // A goal-less obstacle is worth less than stopping anywhere free.
  EXPECT_LT(planner.value({35, 30}), 0.0f);
}

TEST(ValueIterationPlanner, PartialObstaclesBlendBetweenFreeAndObstacle) {
  NavigationProblem p = open_grid();
  set(p.goal, 30, 30, 1.0f);
  VIP planner;
  const Cell c{28, 30};
  const auto value_with = [&](float obstacle) {
    set(p.obstacle, c.x, c.y, obstacle);
    planner.plan(p);
    return planner.value(c);
  };
  const float free = value_with(0.0f);
  const float half = value_with(0.5f);
  const float full = value_with(1.0f);
  EXPECT_LT(full, half);
  EXPECT_LT(half, free);
  EXPECT_FLOAT_EQ(full, VIP::kStopReward + VIP::kObstacleReward);
}

TEST(ValueIterationPlanner, PathGoesThroughTheGapInAWall) {
  NavigationProblem p = open_grid();
  // A wall across the grid at x = 30 with a one-cell gap at y = 50.
  const Cell gap{30, 50};
  for (int y = 0; y < kMapY; ++y) {
    if (y != gap.y) {
      set(p.obstacle, 30, y, 1.0f);
    }
  }
  const Cell goal{40, 30};
  set(p.goal, goal.x, goal.y, 1.0f);
  VIP planner;
  planner.plan(p);
  const std::vector<Cell> path = greedy_path(planner, {20, 30});
  ASSERT_EQ(path.back(), goal);
  bool through_gap = false;
  for (const Cell& c : path) {
    ASSERT_TRUE(in_grid(c.x, c.y));
    EXPECT_EQ(p.obstacle[cell_index(c)], 0.0f) << c.x << "," << c.y;
    through_gap = through_gap || c == gap;
  }
  EXPECT_TRUE(through_gap);
  // The shortest way: 10 + 20 across to the gap's row and back, and 20 along x.
  EXPECT_EQ(path.size(), 1u + 10u + 20u + 20u + 10u);
}

TEST(ValueIterationPlanner, NoReachableGoalMeansStop) {
  NavigationProblem p = open_grid();
  // The goal is walled in.
  set(p.goal, 30, 30, 1.0f);
  for (int d = -1; d <= 1; ++d) {
    set(p.obstacle, 29, 30 + d, 1.0f);
    set(p.obstacle, 31, 30 + d, 1.0f);
    set(p.obstacle, 30 + d, 29, 1.0f);
    set(p.obstacle, 30 + d, 31, 1.0f);
  }
  VIP planner;
  planner.plan(p);
  // Stop's small positive reward beats wandering forever.
  EXPECT_EQ(planner.best_action({10, 10}), GridAction::kStop);
  EXPECT_FLOAT_EQ(planner.value({10, 10}), VIP::kStopReward);
}

TEST(ValueIterationPlanner, FailedActionPenaltyChangesTheChoice) {
  NavigationProblem p = open_grid();
  set(p.goal, 40, 40, 1.0f);
  VIP planner;
  planner.plan(p);
  const Cell c{30, 30};
  // Diagonal to the goal: +x and +y are both good; a failed +x gives the other one.
  const GridAction first = planner.best_action(c);
  ASSERT_TRUE(first == GridAction::kPlusX || first == GridAction::kPlusY);
  std::array<bool, 4> failed{};
  failed[static_cast<int>(first)] = true;
  const GridAction second = planner.best_action(c, failed);
  EXPECT_NE(second, first);
  EXPECT_TRUE(second == GridAction::kPlusX || second == GridAction::kPlusY);
  // With both failed, the next best is a move away (still better than stopping here).
  failed[static_cast<int>(second)] = true;
  const GridAction third = planner.best_action(c, failed);
  EXPECT_TRUE(third == GridAction::kMinusX || third == GridAction::kMinusY);
  // With every move failed, Stop.
  failed = {true, true, true, true};
  EXPECT_EQ(planner.best_action(c, failed), GridAction::kStop);
}

TEST(ValueIterationPlanner, TiesGoToTheLowestAction) {
  // Midway between two goals the problem is mirror-symmetric: the two moves tie exactly.
  NavigationProblem px = open_grid();
  set(px.goal, 20, 30, 1.0f);
  set(px.goal, 40, 30, 1.0f);
  VIP planner;
  planner.plan(px);
  const Cell c{30, 30};
  ASSERT_EQ(planner.q(c, GridAction::kPlusX), planner.q(c, GridAction::kMinusX));
  EXPECT_EQ(planner.best_action(c), GridAction::kPlusX);
  NavigationProblem py = open_grid();
  set(py.goal, 30, 20, 1.0f);
  set(py.goal, 30, 40, 1.0f);
  planner.plan(py);
  ASSERT_EQ(planner.q(c, GridAction::kPlusY), planner.q(c, GridAction::kMinusY));
  EXPECT_EQ(planner.best_action(c), GridAction::kPlusY);
  // Stop is last among equals: in an obstacle cell whose goal reward cancels Stop's 0.001,
  // every action is worth exactly -0.9.
  NavigationProblem ps = open_grid();
  set(ps.obstacle, 10, 10, 1.0f);
  set(ps.goal, 10, 10, -VIP::kStopReward);
  planner.plan(ps);
  ASSERT_EQ(planner.q({10, 10}, GridAction::kStop), planner.q({10, 10}, GridAction::kPlusX));
  EXPECT_EQ(planner.best_action({10, 10}), GridAction::kPlusX);
}

TEST(ValueIterationPlanner, UnobservedCostPrefersTheObservedRoute) {
  // A block between start and goal with two equally long ways round, at y < 25 and y > 35.
  const Cell start{20, 30};
  const Cell goal{40, 30};
  for (const bool unobserved_low : {true, false}) {
    NavigationProblem p = open_grid();
    for (int x = 25; x <= 35; ++x) {
      for (int y = 25; y <= 35; ++y) {
        set(p.obstacle, x, y, 1.0f);
      }
    }
    set(p.goal, goal.x, goal.y, 1.0f);
    // One side's floor is unseen (the start and goal rows stay observed).
    for (int x = 0; x < kMapX; ++x) {
      for (int y = 0; y < kMapY; ++y) {
        if (unobserved_low ? y < 30 : y > 30) {
          set(p.unobserved, x, y, 1.0f);
        }
      }
    }
    VIP planner;
    planner.plan(p);
    const std::vector<Cell> path = greedy_path(planner, start);
    ASSERT_EQ(path.back(), goal) << unobserved_low;
    for (const Cell& c : path) {
      EXPECT_EQ(p.unobserved[cell_index(c)], 0.0f) << unobserved_low << " " << c.x << "," << c.y;
      EXPECT_EQ(p.obstacle[cell_index(c)], 0.0f);
    }
  }
}

TEST(ValueIterationPlanner, UnobservedCostIsPaidByTheCellTheStepStartsFrom) {
  NavigationProblem p = open_grid();
  set(p.goal, 30, 30, 1.0f);
  VIP seen;
  seen.plan(p);
  const float step_to_goal = seen.q({29, 30}, GridAction::kPlusX);
  // An unseen goal cell costs a step into it nothing (only slips change, by far less).
  set(p.unobserved, 30, 30, 1.0f);
  VIP unseen_goal;
  unseen_goal.plan(p);
  EXPECT_NEAR(unseen_goal.q({29, 30}, GridAction::kPlusX), step_to_goal, 1e-3f);
  EXPECT_FLOAT_EQ(unseen_goal.value({30, 30}), seen.value({30, 30}));
  // An unseen start cell costs the step 0.02 (plus the slips' small share).
  set(p.unobserved, 30, 30, 0.0f);
  set(p.unobserved, 29, 30, 1.0f);
  VIP unseen_start;
  unseen_start.plan(p);
  EXPECT_NEAR(unseen_start.q({29, 30}, GridAction::kPlusX),
              step_to_goal + VIP::kUnobservedStepReward, 1e-3f);
}

TEST(ValueIterationPlanner, BadSizesThrowNamingTheField) {
  for (const std::string field : {"obstacle", "goal", "unobserved"}) {
    NavigationProblem p = open_grid();
    std::vector<float>& m =
        field == "obstacle" ? p.obstacle : (field == "goal" ? p.goal : p.unobserved);
    m.resize(60 * 60);
    VIP planner;
    try {
      planner.plan(p);
      ADD_FAILURE() << field << ": no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

TEST(ValueIterationPlanner, QueriesBeforePlanOrOutsideTheGridThrow) {
  VIP planner;
  EXPECT_THROW(planner.q({0, 0}, GridAction::kStop), std::logic_error);
  planner.plan(open_grid());
  EXPECT_THROW(planner.q({61, 0}, GridAction::kStop), std::out_of_range);
  EXPECT_THROW(planner.best_action({0, -1}), std::out_of_range);
}

TEST(ValueIterationPlanner, TheGridEdgeIsAWall) {
  NavigationProblem p = open_grid();
  const Cell goal{0, 30};
  set(p.goal, goal.x, goal.y, 1.0f);
  VIP planner;
  planner.plan(p);
  // At the edge, a step off the grid ends like a step into an obstacle.
  EXPECT_LT(planner.q(goal, GridAction::kMinusX), 0.0f);
  EXPECT_LT(planner.q({0, 40}, GridAction::kMinusX), planner.q({0, 40}, GridAction::kStop));
  EXPECT_EQ(planner.best_action(goal), GridAction::kStop);
  // Slips off the edge are as costly as into a wall: the path keeps a cell away from it.
  const std::vector<Cell> path = greedy_path(planner, {0, 40});
  ASSERT_EQ(path.back(), goal);
  EXPECT_EQ(path[1], (Cell{1, 40}));
  for (const Cell& c : path) {
    EXPECT_TRUE(in_grid(c.x, c.y));
  }
}

}  // namespace
}  // namespace hlsm
