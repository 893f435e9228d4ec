#pragma once
// Explore: look around (3 x RotateLeft); then walk to exploration positions on the boundary
// of the observed floor (a new one each time one is reached, up to 3 goals and 40
// navigation steps), look around again (LookUp, 3 x RotateLeft, LookDown), and repeat.
// Passes as soon as `found` says the map holds the argument.

#include <functional>
#include <memory>

#include "hlsm/lowlevel/skill.h"

namespace hlsm {

class ExploreSkill : public Skill {
 public:
  static constexpr int kGoalsPerRound = 3;
  static constexpr int kStepsPerRound = 40;

  explicit ExploreSkill(std::function<bool(const VoxelMap&)> found);
  SkillStep act(const SkillContext& context) override;
  std::string name() const override { return "Explore"; }

 private:
  enum class Phase { kTurn, kNavigate, kLookAround };
  std::function<bool(const VoxelMap&)> found_;
  Phase phase_ = Phase::kTurn;
  int turn_ = 0;   // actions done of the current look-around
  int goals_ = 0;  // goals of this round
  int steps_ = 0;  // navigation steps of this round
  std::unique_ptr<Skill> go_to_;
};

}  // namespace hlsm
