#pragma once
// GoTo: value iteration over the current obstacle map, recomputed every step; the agent
// takes the best grid action at its cell, turning to its heading first. Passes when Stop is
// best, fails after a step budget.

#include <vector>

#include "hlsm/lowlevel/skill.h"

namespace hlsm {

// The goal reward of one target cell, blurred by HLSM's 5x5 partial-credit kernel: 1.0 at
// the cell, 0.6 one cell away, 0.2 two cells away.
std::vector<float> goal_around(const Cell& target);

class GoToSkill : public Skill {
 public:
  GoToSkill(std::vector<float> goal, int max_steps);
  SkillStep act(const SkillContext& context) override;
  std::string name() const override { return "GoTo"; }

 private:
  std::vector<float> goal_;
  int max_steps_;
  int steps_ = 0;
};

}  // namespace hlsm
