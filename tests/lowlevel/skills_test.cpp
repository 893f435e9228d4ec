// The low-level skills (docs/agent.md) driven step by step: the agent is simulated by
// applying each returned action to a PoseTracker, on hand-made affordance grids.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/core/ontology.h"
#include "hlsm/lowlevel/explore_skill.h"
#include "hlsm/lowlevel/go_for_skill.h"
#include "hlsm/lowlevel/go_to_skill.h"
#include "hlsm/lowlevel/interact_skill.h"
#include "hlsm/lowlevel/interaction_mask.h"
#include "hlsm/lowlevel/primitive_skills.h"
#include "hlsm/lowlevel/skill.h"

#include "percept_fixtures.h"

namespace hlsm {
namespace {

constexpr int kW = 300;
constexpr int kH = 300;
constexpr Cell kStart{kStartCell, kStartCell};

float& channel_at(std::vector<float>& affordances, int channel, int x, int y) {
  return affordances[static_cast<std::size_t>(channel) * kGridCells + cell_index(x, y)];
}

// Everything a skill needs, with a simulated agent: `apply` plays an action out on the
// pose (a MoveAhead into a cell of `blocked` fails and is remembered as the agent would).
struct Harness {
  VoxelMap map;
  std::vector<float> affordances = std::vector<float>(kNumAffordances * kGridCells, 0.0f);
  Percept percept =
      Percept::from_labels(std::vector<float>(kW * kH, 2.0f), std::vector<int>(kW* kH, -1), kW, kH);
  PoseTracker pose;
  NavigationMemory memory;
  Rng rng{7};
  ValueIterationPlanner planner;
  bool last_success = true;
  std::string last_error;
  std::set<Cell> blocked;  // the true obstacles of the simulated world
  int failed_moves = 0;

  Harness() {
    for (int x = 0; x < kMapX; ++x) {
      for (int y = 0; y < kMapY; ++y) {
        channel_at(affordances, 0, x, y) = 1.0f;  // all observed
      }
    }
  }

  // A known obstacle: in the map's obstacle channel and in the world.
  void add_wall(int x, int y) {
    channel_at(affordances, 1, x, y) = 1.0f;
    blocked.insert({x, y});
  }

  SkillContext context() {
    SkillContext c;
    c.map = &map;
    c.affordances = &affordances;
    c.percept = &percept;
    c.pose = &pose;
    c.memory = &memory;
    c.last_action_success = last_success;
    c.last_action_error = last_error;
    c.rng = &rng;
    c.planner = &planner;
    return c;
  }

  Cell agent() const { return agent_cell(pose); }

  void apply(const Action& action) {
    last_error.clear();
    if (action.type == ActionType::kMoveAhead) {
      const Cell from = agent();
      const int heading = pose.yaw_quarters();
      const Cell to{from.x + kHeadingDx[heading], from.y + kHeadingDy[heading]};
      const bool ok = blocked.count(to) == 0 && in_grid(to.x, to.y);
      pose.update(ActionType::kMoveAhead, ok);
      memory.record_move(from, heading, ok);
      last_success = ok;
      failed_moves += ok ? 0 : 1;
      if (!ok) {
        last_error = "blocked";
      }
      return;
    }
    pose.update(action.type, true);
    last_success = true;
  }
};

// Runs `skill` until it finishes (at most `limit` actions), applying every action; returns
// the final step and fills `actions` and the cells visited (after each action).
SkillStep run_skill(Skill& skill, Harness& h, std::vector<ActionType>* actions,
                    std::vector<Cell>* cells = nullptr, int limit = 400) {
  for (int i = 0; i < limit; ++i) {
    const SkillStep step = skill.act(h.context());
    if (!step.running()) {
      return step;
    }
    actions->push_back(step.action.type);
    h.apply(step.action);
    if (cells != nullptr) {
      cells->push_back(h.agent());
    }
  }
  ADD_FAILURE() << skill.name() << " did not finish in " << limit << " actions";
  return SkillStep::fail(SkillFailure::kNone, "did not finish");
}

// --- Init, RotateToYaw, TiltToPitch --------------------------------------------------------

TEST(InitSkill, FourRotateLeftThenPasses) {
  Harness h;
  InitSkill init;
  for (int i = 0; i < 4; ++i) {
    const SkillStep step = init.act(h.context());
    ASSERT_TRUE(step.running()) << i;
    EXPECT_EQ(step.action.type, ActionType::kRotateLeft) << i;
    h.apply(step.action);
  }
  const SkillStep done = init.act(h.context());
  EXPECT_EQ(done.status, SkillStatus::kPassed);
  EXPECT_EQ(h.pose.yaw_quarters(), 0);  // a full circle
  EXPECT_EQ(init.name(), "Init");
}

TEST(RotateToYawSkill, TurnsTheShortWay) {
  struct Case {
    int target;
    std::vector<ActionType> expected;
  };
  const std::vector<Case> cases = {
      {0, {}},
      {1, {ActionType::kRotateLeft}},
      {2, {ActionType::kRotateLeft, ActionType::kRotateLeft}},
      {3, {ActionType::kRotateRight}},   // three quarters left = one right
      {-1, {ActionType::kRotateRight}},  // normalised to 3
      {5, {ActionType::kRotateLeft}},    // normalised to 1
  };
  for (const Case& c : cases) {
    Harness h;
    RotateToYawSkill rotate(c.target);
    std::vector<ActionType> actions;
    const SkillStep step = run_skill(rotate, h, &actions);
    EXPECT_EQ(step.status, SkillStatus::kPassed) << c.target;
    EXPECT_EQ(actions, c.expected) << c.target;
    EXPECT_EQ(h.pose.yaw_quarters(), ((c.target % 4) + 4) % 4) << c.target;
  }
}

TEST(RotateToYawSkill, PassesAtOnceWhenFacingAndFailsWhenTurningDoesNothing) {
  Harness h;
  h.pose.update(ActionType::kRotateRight, true);  // facing 3
  RotateToYawSkill facing(3);
  EXPECT_EQ(facing.act(h.context()).status, SkillStatus::kPassed);

  // An environment where rotations do nothing: four tries, then a navigation failure.
  RotateToYawSkill stuck(1);
  for (int i = 0; i < 4; ++i) {
    const SkillStep step = stuck.act(h.context());
    ASSERT_TRUE(step.running()) << i;
    EXPECT_EQ(step.action.type, ActionType::kRotateLeft) << i;  // from 3 to 1: two left
  }
  const SkillStep step = stuck.act(h.context());
  EXPECT_EQ(step.status, SkillStatus::kFailed);
  EXPECT_EQ(step.failure, SkillFailure::kNavigation);
}

TEST(TiltToPitchSkill, StepsBy15DegreesToTheTarget) {
  struct Case {
    int target;
    std::vector<ActionType> expected;
    int final_pitch;
  };
  const std::vector<Case> cases = {
      {30, {}, 30},
      {60, {ActionType::kLookDown, ActionType::kLookDown}, 60},
      {0, {ActionType::kLookUp, ActionType::kLookUp}, 0},
      {-30, std::vector<ActionType>(4, ActionType::kLookUp), -30},
      {37, {}, 30},                       // |error| 7 <= 7.5: close enough
      {23, {}, 30},                       // |error| 7
      {38, {ActionType::kLookDown}, 45},  // error 8, then -7
      {22, {ActionType::kLookUp}, 15},    // error -8, then 7
      {90, std::vector<ActionType>(3, ActionType::kLookDown), 75},  // clamped to 75
      {-90, std::vector<ActionType>(7, ActionType::kLookUp), -75},  // clamped to -75
  };
  for (const Case& c : cases) {
    Harness h;
    TiltToPitchSkill tilt(c.target);
    std::vector<ActionType> actions;
    const SkillStep step = run_skill(tilt, h, &actions);
    EXPECT_EQ(step.status, SkillStatus::kPassed) << c.target;
    EXPECT_EQ(actions, c.expected) << c.target;
    EXPECT_EQ(h.pose.pitch_degrees(), c.final_pitch) << c.target;
  }
}

TEST(TiltToPitchSkill, StopsWhereItIsWhenALookFails) {
  Harness h;
  TiltToPitchSkill tilt(60);
  // A failure reported before the skill moved (the previous skill's) does not stop it.
  h.last_success = false;
  SkillStep step = tilt.act(h.context());
  ASSERT_TRUE(step.running());
  EXPECT_EQ(step.action.type, ActionType::kLookDown);
  h.pose.update(ActionType::kLookDown, true);
  h.last_success = true;
  step = tilt.act(h.context());
  ASSERT_TRUE(step.running());
  EXPECT_EQ(step.action.type, ActionType::kLookDown);
  h.pose.update(ActionType::kLookDown, false);  // at the simulator's limit
  h.last_success = false;
  step = tilt.act(h.context());
  EXPECT_EQ(step.status, SkillStatus::kPassed);
  EXPECT_EQ(h.pose.pitch_degrees(), 45);
}

// --- NavigationMemory and the planner's grids ------------------------------------------------

TEST(NavigationMemory, MarksBumpersAndForgetsFailedMovesAfterThreeFromACell) {
  NavigationMemory memory;
  const Cell c{30, 30};
  memory.record_move(c, 0, true);
  EXPECT_TRUE(memory.bumpers().empty());
  EXPECT_EQ(memory.failed_from(c), (std::array<bool, 4>{false, false, false, false}));

  memory.record_move(c, 0, false);
  EXPECT_TRUE(memory.is_bumper({31, 30}));
  EXPECT_FALSE(memory.is_bumper(c));
  EXPECT_EQ(memory.failed_from(c), (std::array<bool, 4>{true, false, false, false}));

  memory.record_move(c, 1, false);
  memory.record_move(c, 1, false);  // the same move again: still two
  EXPECT_TRUE(memory.is_bumper({30, 31}));
  EXPECT_EQ(memory.failed_from(c), (std::array<bool, 4>{true, true, false, false}));
  // Other cells are unaffected.
  EXPECT_EQ(memory.failed_from({31, 30}), (std::array<bool, 4>{false, false, false, false}));

  memory.record_move(c, 2, false);  // the third: all forgotten, bumpers kept
  EXPECT_EQ(memory.failed_from(c), (std::array<bool, 4>{false, false, false, false}));
  EXPECT_EQ(memory.bumpers(), (std::set<Cell>{{31, 30}, {30, 31}, {29, 30}}));

  memory.record_move({10, 10}, 3, false);
  EXPECT_TRUE(memory.is_bumper({10, 9}));
  EXPECT_EQ(memory.failed_from({10, 10}), (std::array<bool, 4>{false, false, false, true}));
  EXPECT_EQ(memory.failed_from(c), (std::array<bool, 4>{false, false, false, false}));
}

TEST(SkillContext, ObstaclesAddBumpersClampAndFreeTheAgentsCell) {
  Harness h;
  channel_at(h.affordances, 1, 40, 40) = 2.5f;  // obstacle sums are not clamped upstream
  channel_at(h.affordances, 1, 41, 40) = 0.25f;
  channel_at(h.affordances, 1, kStartCell, kStartCell) = 1.0f;  // the agent stands here
  h.memory.record_move({20, 20}, 1, false);                     // bumper (20, 21)
  channel_at(h.affordances, 0, 5, 6) = 0.0f;                    // one unobserved column
  channel_at(h.affordances, 0, 5, 7) = 0.5f;                    // not more than half: unseen
  const SkillContext c = h.context();
  const std::vector<float> obstacles = c.obstacles();
  ASSERT_EQ(obstacles.size(), static_cast<std::size_t>(kGridCells));
  EXPECT_EQ(obstacles[cell_index(40, 40)], 1.0f);
  EXPECT_EQ(obstacles[cell_index(41, 40)], 0.25f);
  EXPECT_EQ(obstacles[cell_index(kStartCell, kStartCell)], 0.0f);
  EXPECT_EQ(obstacles[cell_index(20, 21)], 1.0f);
  EXPECT_EQ(std::count(obstacles.begin(), obstacles.end(), 0.0f), kGridCells - 3);
  const std::vector<float> unobserved = c.unobserved();
  EXPECT_EQ(unobserved[cell_index(5, 6)], 1.0f);
  EXPECT_EQ(unobserved[cell_index(5, 7)], 1.0f);
  EXPECT_EQ(std::count(unobserved.begin(), unobserved.end(), 1.0f), 2);
}

// --- GoTo ---------------------------------------------------------------------------------

TEST(GoalAround, PartialCreditRings) {
  const Cell target{20, 40};
  const std::vector<float> goal = goal_around(target);
  ASSERT_EQ(goal.size(), static_cast<std::size_t>(kGridCells));
  EXPECT_FLOAT_EQ(goal[cell_index(20, 40)], 1.0f);
  EXPECT_FLOAT_EQ(goal[cell_index(21, 40)], 0.6f);
  EXPECT_FLOAT_EQ(goal[cell_index(19, 39)], 0.6f);
  EXPECT_FLOAT_EQ(goal[cell_index(20, 42)], 0.2f);
  EXPECT_FLOAT_EQ(goal[cell_index(18, 41)], 0.2f);
  EXPECT_FLOAT_EQ(goal[cell_index(22, 38)], 0.2f);
  EXPECT_EQ(goal[cell_index(23, 40)], 0.0f);
  EXPECT_EQ(goal[cell_index(20, 37)], 0.0f);
  // 1 + 8 x 0.6 + 16 x 0.2, nothing else.
  float sum = 0.0f;
  for (const float v : goal) {
    sum += v;
  }
  EXPECT_NEAR(sum, 1.0f + 8 * 0.6f + 16 * 0.2f, 1e-5f);

  // At the corner only the cells inside the grid get credit.
  const std::vector<float> corner = goal_around({0, 0});
  EXPECT_FLOAT_EQ(corner[cell_index(0, 0)], 1.0f);
  EXPECT_FLOAT_EQ(corner[cell_index(1, 1)], 0.6f);
  EXPECT_FLOAT_EQ(corner[cell_index(2, 0)], 0.2f);
  EXPECT_EQ(std::count_if(corner.begin(), corner.end(), [](float v) { return v > 0.0f; }), 9);
}

TEST(GoToSkill, ReachesTheGoalThroughTheGapInAWall) {
  Harness h;
  // A wall across the whole grid at x = 33, open only at y = 27.
  for (int y = 0; y < kMapY; ++y) {
    if (y != 27) {
      h.add_wall(33, y);
    }
  }
  const Cell goal{36, 30};
  GoToSkill go(goal_around(goal), 100);
  std::vector<ActionType> actions;
  std::vector<Cell> cells;
  const SkillStep step = run_skill(go, h, &actions, &cells);
  EXPECT_EQ(step.status, SkillStatus::kPassed) << step.detail;
  EXPECT_EQ(h.agent(), goal);
  EXPECT_EQ(h.failed_moves, 0);  // never tried to walk into the known wall
  for (const Cell& c : cells) {
    EXPECT_EQ(h.blocked.count(c), 0u) << c.x << "," << c.y;
  }
  EXPECT_NE(std::find(cells.begin(), cells.end(), Cell{33, 27}), cells.end());
  // Manhattan distance via the gap: (30,30) -> (33,27) -> (36,30) is 12 moves, plus turns.
  EXPECT_EQ(std::count(actions.begin(), actions.end(), ActionType::kMoveAhead), 12);
  EXPECT_LE(actions.size(), 20u);
}

TEST(GoToSkill, GoesStraightAndStopsOnTheGoalInTheOpen) {
  Harness h;
  GoToSkill go(goal_around({34, 30}), 50);
  std::vector<ActionType> actions;
  const SkillStep step = run_skill(go, h, &actions);
  EXPECT_EQ(step.status, SkillStatus::kPassed);
  EXPECT_EQ(actions, std::vector<ActionType>(4, ActionType::kMoveAhead));
  EXPECT_EQ(h.agent(), (Cell{34, 30}));
  // Already there: passes without an action.
  GoToSkill again(goal_around({34, 30}), 50);
  EXPECT_EQ(again.act(h.context()).status, SkillStatus::kPassed);
}

TEST(GoToSkill, TurnsToTheHeadingBeforeMoving) {
  Harness h;
  GoToSkill go(goal_around({30, 27}), 50);  // along -y: one RotateRight, then ahead
  std::vector<ActionType> actions;
  const SkillStep step = run_skill(go, h, &actions);
  EXPECT_EQ(step.status, SkillStatus::kPassed);
  EXPECT_EQ(actions, (std::vector<ActionType>{ActionType::kRotateRight, ActionType::kMoveAhead,
                                              ActionType::kMoveAhead, ActionType::kMoveAhead}));
  EXPECT_EQ(h.agent(), (Cell{30, 27}));
}

TEST(GoToSkill, LearnsAnUnmappedObstacleFromAFailedMoveAndGoesAround) {
  Harness h;
  h.blocked.insert({31, 30});  // in the world, not in the map
  const Cell goal{34, 30};
  GoToSkill go(goal_around(goal), 50);
  std::vector<ActionType> actions;
  std::vector<Cell> cells;
  const SkillStep step = run_skill(go, h, &actions, &cells);
  EXPECT_EQ(step.status, SkillStatus::kPassed);
  EXPECT_EQ(h.agent(), goal);
  EXPECT_EQ(h.failed_moves, 1);
  EXPECT_TRUE(h.memory.is_bumper({31, 30}));
  ASSERT_FALSE(actions.empty());
  EXPECT_EQ(actions[0], ActionType::kMoveAhead);  // the straight way first
  EXPECT_EQ(std::count(cells.begin(), cells.end(), Cell{31, 30}), 0);
}

TEST(GoToSkill, FailsAfterItsStepBudgetWhenTheGoalIsWalledOff) {
  Harness h;
  // A wall the map does not show, right across the grid: every attempt bumps into it.
  for (int y = 0; y < kMapY; ++y) {
    h.blocked.insert({33, y});
  }
  constexpr int kBudget = 30;
  GoToSkill go(goal_around({36, 30}), kBudget);
  std::vector<ActionType> actions;
  std::vector<Cell> cells;
  const SkillStep step = run_skill(go, h, &actions, &cells);
  EXPECT_EQ(step.status, SkillStatus::kFailed);
  EXPECT_EQ(step.failure, SkillFailure::kNavigation);
  EXPECT_EQ(step.detail, "goal not reached in 30 steps");
  EXPECT_EQ(actions.size(), static_cast<std::size_t>(kBudget));
  EXPECT_GT(h.failed_moves, 1);
  for (const Cell& c : cells) {
    EXPECT_LT(c.x, 33) << c.x << "," << c.y;
  }
  // Every failed move left a bumper on the wall.
  for (const Cell& b : h.memory.bumpers()) {
    EXPECT_EQ(b.x, 33) << b.y;
  }
  EXPECT_EQ(static_cast<int>(h.memory.bumpers().size()), h.failed_moves);
}

TEST(GoToSkill, StopsWhereItIsWhenTheMapShowsTheGoalUnreachable) {
  // As the original intends (go_to.py: the small stop reward makes the agent stop when the
  // goal cannot be reached), a goal behind a known wall ends GoTo at once.
  Harness h;
  for (int y = 0; y < kMapY; ++y) {
    h.add_wall(33, y);
  }
  GoToSkill go(goal_around({36, 30}), 30);
  const SkillStep step = go.act(h.context());
  EXPECT_EQ(step.status, SkillStatus::kPassed);
  EXPECT_EQ(h.agent(), kStart);
}

// --- GoFor's geometry ---------------------------------------------------------------------

std::vector<float> voxels(std::initializer_list<std::pair<std::array<int, 3>, float>> entries) {
  std::vector<float> mask(kNumVoxels, 0.0f);
  for (const auto& [v, value] : entries) {
    mask[VoxelMap::index(v[0], v[1], v[2])] = value;
  }
  return mask;
}

TEST(FaceMask, YawAndPitchTowardTheMaskVoxel) {
  // Voxel centres: x = (ix - 30) * 0.25, height = (iz - 0.5) * 0.25 + 0.125 = iz * 0.25.
  // (34, 30, 3): 1 m ahead, 0.75 m up: atan2(1.576 - 0.75, 1.0) = 39.6 deg -> 45.
  InteractionPose p = face_mask(kStart, voxels({{{34, 30, 3}, 1.0f}}));
  EXPECT_EQ(p.cell, kStart);
  EXPECT_EQ(p.yaw_quarters, 0);
  EXPECT_EQ(p.pitch_degrees, 45);
  EXPECT_EQ(face_mask(kStart, voxels({{{30, 34, 3}, 1.0f}})).yaw_quarters, 1);
  EXPECT_EQ(face_mask(kStart, voxels({{{26, 30, 3}, 1.0f}})).yaw_quarters, 2);
  EXPECT_EQ(face_mask(kStart, voxels({{{30, 26, 3}, 1.0f}})).yaw_quarters, 3);
  // From another cell: (20, 10) to (20, 14) is along +y.
  p = face_mask({20, 10}, voxels({{{20, 14, 3}, 1.0f}}));
  EXPECT_EQ(p.cell, (Cell{20, 10}));
  EXPECT_EQ(p.yaw_quarters, 1);
  EXPECT_EQ(p.pitch_degrees, 45);
  // Up high (2.25 m, 1 m ahead): atan2(-0.674, 1) = -34 deg -> -30; level at 1.5 m: 0 deg
  // (atan2(0.076, 1) = 4.3 deg rounds to 0).
  EXPECT_EQ(face_mask(kStart, voxels({{{34, 30, 9}, 1.0f}})).pitch_degrees, -30);
  EXPECT_EQ(face_mask(kStart, voxels({{{34, 30, 6}, 1.0f}})).pitch_degrees, 0);
  // On the floor one cell ahead: atan2(1.576, 0.25) = 81 deg, clamped to 60.
  EXPECT_EQ(face_mask(kStart, voxels({{{31, 30, 0}, 1.0f}})).pitch_degrees, 60);
  // The centroid is weighted: 3 x (1, 0) + 1 x (0, 1) is at 18 deg -> +x; reversed, 72 deg.
  EXPECT_EQ(face_mask(kStart, voxels({{{34, 30, 3}, 0.75f}, {{30, 34, 3}, 0.25f}})).yaw_quarters,
            0);
  EXPECT_EQ(face_mask(kStart, voxels({{{34, 30, 3}, 0.25f}, {{30, 34, 3}, 0.75f}})).yaw_quarters,
            1);
  // An empty mask: the defaults.
  p = face_mask(kStart, std::vector<float>(kNumVoxels, 0.0f));
  EXPECT_EQ(p.yaw_quarters, 0);
  EXPECT_EQ(p.pitch_degrees, 30);
}

TEST(MaskInReach, WithinOneAndAQuarterMetresOfTheCell) {
  EXPECT_TRUE(mask_in_reach(kStart, voxels({{{35, 30, 3}, 1.0f}})));   // 1.25 m
  EXPECT_FALSE(mask_in_reach(kStart, voxels({{{36, 30, 3}, 1.0f}})));  // 1.5 m
  EXPECT_TRUE(mask_in_reach(kStart, voxels({{{34, 33, 0}, 1.0f}})));   // hypot(1, 0.75)
  EXPECT_FALSE(mask_in_reach(kStart, voxels({{{34, 34, 0}, 1.0f}})));  // 1.41 m
  EXPECT_TRUE(mask_in_reach(kStart, voxels({{{30, 30, 9}, 1.0f}})));   // right above
  EXPECT_TRUE(mask_in_reach(kStart, voxels({{{25, 30, 3}, 1.0f}})));   // behind counts
  // Only voxels of at least half the peak count.
  EXPECT_FALSE(mask_in_reach(kStart, voxels({{{33, 30, 3}, 0.4f}, {{40, 30, 3}, 1.0f}})));
  EXPECT_TRUE(mask_in_reach(kStart, voxels({{{33, 30, 3}, 0.5f}, {{40, 30, 3}, 1.0f}})));
  EXPECT_FALSE(mask_in_reach(kStart, std::vector<float>(kNumVoxels, 0.0f)));
}

// --- GoFor --------------------------------------------------------------------------------

// A pose model that proposes one fixed pose, or none.
class OnePoseModel : public InteractionPoseModel {
 public:
  explicit OnePoseModel(std::optional<InteractionPose> pose) : pose_(pose) {}
  std::optional<InteractionPose> sample(const InteractionPoseQuery& query, Rng&) const override {
    ++calls;
    EXPECT_NE(query.obstacle, nullptr);
    EXPECT_NE(query.tried, nullptr);
    return pose_;
  }
  mutable int calls = 0;

 private:
  std::optional<InteractionPose> pose_;
};

TEST(GoForSkill, WalksToThePoseThenTurnsAndTilts) {
  Harness h;
  InteractionPose pose;
  pose.cell = {32, 31};
  pose.yaw_quarters = 1;
  pose.pitch_degrees = 45;
  OnePoseModel model(pose);
  TriedPoses tried;
  const std::vector<float> mask = voxels({{{32, 34, 3}, 1.0f}});
  GoForSkill go_for(&mask, SubgoalType::kPickup, &model, &tried);
  std::vector<ActionType> actions;
  const SkillStep step = run_skill(go_for, h, &actions);
  EXPECT_EQ(step.status, SkillStatus::kPassed) << step.detail;
  EXPECT_EQ(h.agent(), (Cell{32, 31}));
  EXPECT_EQ(h.pose.yaw_quarters(), 1);
  EXPECT_EQ(h.pose.pitch_degrees(), 45);
  EXPECT_EQ(model.calls, 1);
  EXPECT_EQ(tried, (TriedPoses{{{32, 31}, 1}}));
  EXPECT_EQ(std::count(actions.begin(), actions.end(), ActionType::kMoveAhead), 3);
  ASSERT_FALSE(actions.empty());
  EXPECT_EQ(actions.back(), ActionType::kLookDown);  // the tilt comes last
}

TEST(GoForSkill, WithoutAPoseForgetsTheTriedOnesOnceThenFails) {
  Harness h;
  OnePoseModel model(std::nullopt);
  TriedPoses tried = {{{10, 10}, 2}};
  const std::vector<float> mask = voxels({{{34, 30, 3}, 1.0f}});
  GoForSkill go_for(&mask, SubgoalType::kOpen, &model, &tried);
  const SkillStep step = go_for.act(h.context());
  EXPECT_EQ(step.status, SkillStatus::kFailed);
  EXPECT_EQ(step.failure, SkillFailure::kNavigation);
  EXPECT_EQ(model.calls, 2);
  EXPECT_TRUE(tried.empty());
}

// --- Explore ------------------------------------------------------------------------------

TEST(ExploreSkill, PassesAtOnceWhenFound) {
  Harness h;
  int calls = 0;
  ExploreSkill explore([&calls](const VoxelMap&) {
    ++calls;
    return true;
  });
  EXPECT_EQ(explore.act(h.context()).status, SkillStatus::kPassed);
  EXPECT_EQ(calls, 1);
}

TEST(ExploreSkill, StartsWithThreeRotateLeftAndStopsWhenFound) {
  Harness h;
  bool found = false;
  ExploreSkill explore([&found](const VoxelMap&) { return found; });
  for (int i = 0; i < 3; ++i) {
    const SkillStep step = explore.act(h.context());
    ASSERT_TRUE(step.running()) << i;
    EXPECT_EQ(step.action.type, ActionType::kRotateLeft) << i;
    h.apply(step.action);
  }
  // An empty map has nowhere to go: exploring fails, saying the target was not found.
  ExploreSkill copy([&found](const VoxelMap&) { return found; });
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(copy.act(h.context()).running());
  }
  const SkillStep nowhere = copy.act(h.context());
  EXPECT_EQ(nowhere.status, SkillStatus::kFailed);
  EXPECT_EQ(nowhere.failure, SkillFailure::kTargetNotFound);
  // Found in the meantime: passes.
  found = true;
  EXPECT_EQ(explore.act(h.context()).status, SkillStatus::kPassed);
}

// The floor seen from the start's camera (pitched 30 degrees down), up to `max_depth`.
Percept floor_percept(double max_depth) {
  return testing::floor_percept(class_index("Floor"), max_depth);
}

// Explore for `steps` actions on a map of the floor seen all around from the start up to
// `max_depth`; returns the lengths of the navigation phases, each checked to be closed by
// the look-around.
std::vector<int> explore_rounds(double max_depth, int steps) {
  Harness h;
  const Percept floor = floor_percept(max_depth);
  for (int yaw = 0; yaw < 4; ++yaw) {
    CameraPose cam;
    cam.yaw = yaw * M_PI / 2.0;
    cam.pitch = M_PI / 6.0;
    h.map.update(floor, cam);
  }
  h.affordances = h.map.affordances();
  ExploreSkill explore([](const VoxelMap&) { return false; });
  std::vector<ActionType> actions;
  for (int i = 0; i < steps; ++i) {
    const SkillStep step = explore.act(h.context());
    EXPECT_TRUE(step.running()) << i << ": " << step.detail;
    if (!step.running()) {
      return {};
    }
    actions.push_back(step.action.type);
    h.apply(step.action);
  }
  EXPECT_EQ(std::vector<ActionType>(actions.begin(), actions.begin() + 3),
            std::vector<ActionType>(3, ActionType::kRotateLeft));
  // After the first turn: rounds of navigation (moves and turns only, at most 40 of them,
  // some moves), each closed by the look-around.
  const std::vector<ActionType> look_around = {ActionType::kLookUp, ActionType::kRotateLeft,
                                               ActionType::kRotateLeft, ActionType::kRotateLeft,
                                               ActionType::kLookDown};
  std::size_t i = 3;
  int rounds = 0;
  std::vector<int> lengths;
  while (true) {
    const auto up = std::find(actions.begin() + i, actions.end(), ActionType::kLookUp);
    const std::size_t navigation = (up - actions.begin()) - i;
    if (up == actions.end() || up + 5 > actions.end()) {
      EXPECT_LE(navigation, 40u);
      break;
    }
    EXPECT_GE(navigation, 1u) << "round " << rounds;
    EXPECT_LE(navigation, 40u) << "round " << rounds;
    EXPECT_GT(std::count(actions.begin() + i, up, ActionType::kMoveAhead), 0) << rounds;
    EXPECT_EQ(std::count(actions.begin() + i, up, ActionType::kLookDown), 0) << rounds;
    EXPECT_EQ(std::vector<ActionType>(up, up + 5), look_around) << "round " << rounds;
    lengths.push_back(static_cast<int>(navigation));
    i = (up - actions.begin()) + 5;
    ++rounds;
  }
  return lengths;
}

TEST(ExploreSkill, WalksToExplorationGoalsForAtMost40StepsThenLooksAround) {
  // Every navigation phase is at most 40 steps (checked in explore_rounds) and ends either
  // on that budget or after 3 goals. Far goals (the boundary 5 m out): the budget ends some.
  const std::vector<int> far = explore_rounds(5.0, 200);
  ASSERT_GE(far.size(), 2u);
  EXPECT_NE(std::find(far.begin(), far.end(), ExploreSkill::kStepsPerRound), far.end());
  // Near goals (a small observed patch): 3 goals end some rounds well before 40 steps.
  const std::vector<int> near = explore_rounds(1.6, 200);
  ASSERT_GE(near.size(), 2u);
  EXPECT_LT(*std::min_element(near.begin(), near.end()), ExploreSkill::kStepsPerRound - 10);
}

// --- Interact -----------------------------------------------------------------------------

// A pose model that always proposes the same pose at the agent's cell.
class FixedPoseModel : public InteractionPoseModel {
 public:
  explicit FixedPoseModel(int yaw, int pitch) : yaw_(yaw), pitch_(pitch) {}
  std::optional<InteractionPose> sample(const InteractionPoseQuery& query, Rng&) const override {
    ++calls;
    InteractionPose pose;
    pose.cell = query.agent;
    pose.yaw_quarters = yaw_;
    pose.pitch_degrees = pitch_;
    return pose;
  }
  mutable int calls = 0;

 private:
  int yaw_;
  int pitch_;
};

struct InteractFixture {
  Harness h;
  int apple = class_index("Apple");
  FixedPoseModel model{0, 45};
  TriedPoses tried;
  std::vector<float> mask;
  CameraPose interaction_camera;

  explicit InteractFixture(int seen_class) {
    h.percept = Percept::from_labels(std::vector<float>(kW * kH, 1.5f),
                                     std::vector<int>(kW * kH, seen_class), kW, kH);
    // The voxel 1.5 m along the view axis from the interaction pose (pitch 45).
    PoseTracker at45;
    at45.update(ActionType::kLookDown, true);
    interaction_camera = at45.camera();
    mask.assign(kNumVoxels, 0.0f);
    int x = 0;
    int y = 0;
    int z = 0;
    EXPECT_TRUE(VoxelMap::voxel_of(interaction_camera.to_map(Vec3(0.0, 0.0, 1.5)), &x, &y, &z));
    EXPECT_EQ(x, 34);
    EXPECT_EQ(y, 30);
    EXPECT_EQ(z, 2);
    mask[VoxelMap::index(x, y, z)] = 1.0f;
  }

  InteractSkill skill() {
    Subgoal subgoal;
    subgoal.type = SubgoalType::kPickup;
    subgoal.argument_class = apple;
    subgoal.argument_mask = mask;
    const std::vector<float> m = mask;
    return InteractSkill(
        subgoal, [m](const VoxelMap&) { return m; }, &model, &tried);
  }
};

TEST(InteractSkill, GoesForThePoseSendsTheMaskedInteractionAndTiltsBack) {
  for (const bool success : {true, false}) {
    SCOPED_TRACE(success ? "success" : "failure");
    InteractFixture f(class_index("Apple"));
    InteractSkill skill = f.skill();
    // GoFor: at the pose's cell already, facing it: only the tilt to 45.
    SkillStep step = skill.act(f.h.context());
    ASSERT_TRUE(step.running());
    EXPECT_EQ(step.action.type, ActionType::kLookDown);
    EXPECT_EQ(skill.phase_name(), "GoFor");
    f.h.apply(step.action);
    EXPECT_EQ(f.model.calls, 1);
    EXPECT_EQ(f.tried, (TriedPoses{{kStart, 0}}));

    // The interaction, with the first-person mask of the argument.
    step = skill.act(f.h.context());
    ASSERT_TRUE(step.running());
    EXPECT_EQ(step.action.type, ActionType::kPickupObject);
    EXPECT_EQ(skill.phase_name(), "Interact");
    ASSERT_TRUE(step.action.mask.has_value());
    EXPECT_EQ(step.action.mask->width, kW);
    EXPECT_EQ(step.action.mask->height, kH);
    const std::vector<std::uint8_t> expected =
        interaction_mask(f.mask, f.h.percept, f.apple, f.interaction_camera);
    EXPECT_EQ(step.action.mask->pixels, expected);
    EXPECT_GT(std::count(expected.begin(), expected.end(), 1), 0);
    EXPECT_EQ(expected[150 * kW + 150], 1);
    EXPECT_EQ(skill.sent_mask(), expected);

    // The environment's answer, then back to the nominal pitch.
    f.h.last_success = success;
    f.h.last_error = success ? "" : "not reachable";
    step = skill.act(f.h.context());
    ASSERT_TRUE(step.running());
    EXPECT_EQ(step.action.type, ActionType::kLookUp);
    EXPECT_EQ(skill.phase_name(), "TiltBack");
    f.h.apply(step.action);
    step = skill.act(f.h.context());
    EXPECT_EQ(f.h.pose.pitch_degrees(), kNominalPitch);
    if (success) {
      EXPECT_EQ(step.status, SkillStatus::kPassed);
    } else {
      EXPECT_EQ(step.status, SkillStatus::kFailed);
      EXPECT_EQ(step.failure, SkillFailure::kInteraction);
      EXPECT_EQ(step.detail, "not reachable");
    }
  }
}

TEST(InteractSkill, FailsWithoutSendingWhenTheInteractionMaskIsEmpty) {
  InteractFixture f(class_index("Mug"));  // the segmentation shows another class there
  InteractSkill skill = f.skill();
  std::vector<ActionType> actions;
  const SkillStep step = run_skill(skill, f.h, &actions);
  EXPECT_EQ(step.status, SkillStatus::kFailed);
  EXPECT_EQ(step.failure, SkillFailure::kInteraction);
  EXPECT_EQ(step.detail, "empty interaction mask");
  // Down to the pose's pitch and back up; no interaction.
  EXPECT_EQ(actions, (std::vector<ActionType>{ActionType::kLookDown, ActionType::kLookUp}));
  EXPECT_TRUE(skill.sent_mask().empty());
  EXPECT_EQ(f.h.pose.pitch_degrees(), kNominalPitch);
}

TEST(InteractSkill, ExploresFirstWhileTheArgumentMaskIsEmpty) {
  Harness h;
  FixedPoseModel model(0, 30);
  TriedPoses tried;
  Subgoal subgoal;
  subgoal.type = SubgoalType::kOpen;
  subgoal.argument_class = class_index("Fridge");
  int asked = 0;
  InteractSkill skill(
      subgoal,
      [&asked](const VoxelMap&) {
        ++asked;
        return std::vector<float>();
      },
      &model, &tried);
  for (int i = 0; i < 3; ++i) {
    const SkillStep step = skill.act(h.context());
    ASSERT_TRUE(step.running()) << i;
    EXPECT_EQ(step.action.type, ActionType::kRotateLeft) << i;
    EXPECT_EQ(skill.phase_name(), "Explore");
    h.apply(step.action);
  }
  EXPECT_EQ(asked, 3);
  EXPECT_EQ(model.calls, 0);
}

}  // namespace
}  // namespace hlsm
