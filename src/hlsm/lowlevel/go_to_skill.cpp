#include "hlsm/lowlevel/go_to_skill.h"

#include <algorithm>
#include <cstdlib>

namespace hlsm {

std::vector<float> goal_around(const Cell& target) {
  std::vector<float> goal(kGridCells, 0.0f);
  for (int dx = -2; dx <= 2; ++dx) {
    for (int dy = -2; dy <= 2; ++dy) {
      const int x = target.x + dx;
      const int y = target.y + dy;
      if (in_grid(x, y)) {
        const int ring = std::max(std::abs(dx), std::abs(dy));
        goal[cell_index(x, y)] = 1.0f - 0.4f * static_cast<float>(ring);
      }
    }
  }
  return goal;
}

GoToSkill::GoToSkill(std::vector<float> goal, int max_steps)
    : goal_(std::move(goal)), max_steps_(max_steps) {}

SkillStep GoToSkill::act(const SkillContext& context) {
  const Cell me = context.agent();
  NavigationProblem problem{context.obstacles(), goal_, context.unobserved()};
  ValueIterationPlanner& planner = *context.planner;
  planner.plan(problem);
  const GridAction best = planner.best_action(me, context.memory->failed_from(me));
  if (best == GridAction::kStop) {
    return SkillStep::pass();
  }
  if (steps_ >= max_steps_) {
    return SkillStep::fail(SkillFailure::kNavigation,
                           "goal not reached in " + std::to_string(max_steps_) + " steps");
  }
  ++steps_;
  const int heading = static_cast<int>(best);
  const int delta = (heading - context.pose->yaw_quarters() + 4) % 4;
  if (delta == 0) {
    return SkillStep::run(Action::navigation(ActionType::kMoveAhead));
  }
  return SkillStep::run(
      Action::navigation(delta == 3 ? ActionType::kRotateRight : ActionType::kRotateLeft));
}

}  // namespace hlsm
