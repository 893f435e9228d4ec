#include "hlsm/lowlevel/explore_skill.h"

#include <array>

#include "hlsm/lowlevel/exploration.h"
#include "hlsm/lowlevel/go_to_skill.h"

namespace hlsm {

namespace {

constexpr std::array<ActionType, 5> kLookAround = {ActionType::kLookUp, ActionType::kRotateLeft,
                                                   ActionType::kRotateLeft, ActionType::kRotateLeft,
                                                   ActionType::kLookDown};

}  // namespace

ExploreSkill::ExploreSkill(std::function<bool(const VoxelMap&)> found) : found_(std::move(found)) {}

SkillStep ExploreSkill::act(const SkillContext& context) {
  if (found_(*context.map)) {
    return SkillStep::pass();
  }
  // Bounded: a round ends in a look-around, which issues actions, so the loop turns at
  // most a few times per call.
  for (int guard = 0; guard < 8; ++guard) {
    switch (phase_) {
      case Phase::kTurn:
        if (turn_ < 3) {
          ++turn_;
          return SkillStep::run(Action::navigation(ActionType::kRotateLeft));
        }
        phase_ = Phase::kNavigate;
        goals_ = 0;
        steps_ = 0;
        break;
      case Phase::kNavigate: {
        if (go_to_) {
          SkillStep step = run_child(&go_to_, context);
          if (step.running()) {
            ++steps_;
            return step;
          }
          if (step.status == SkillStatus::kPassed) {
            ++goals_;
          } else {
            goals_ = kGoalsPerRound;  // out of steps
          }
        }
        if (goals_ >= kGoalsPerRound || steps_ >= kStepsPerRound) {
          phase_ = Phase::kLookAround;
          turn_ = 0;
          break;
        }
        const auto goal = sample_exploration_goal(*context.map, *context.rng);
        if (!goal) {
          return SkillStep::fail(SkillFailure::kTargetNotFound, "nothing left to explore");
        }
        go_to_ = std::make_unique<GoToSkill>(goal_around(*goal), kStepsPerRound - steps_);
        break;
      }
      case Phase::kLookAround:
        if (turn_ < static_cast<int>(kLookAround.size())) {
          return SkillStep::run(Action::navigation(kLookAround[turn_++]));
        }
        phase_ = Phase::kNavigate;
        goals_ = 0;
        steps_ = 0;
        break;
    }
  }
  return SkillStep::fail(SkillFailure::kTargetNotFound, "exploration makes no progress");
}

}  // namespace hlsm
