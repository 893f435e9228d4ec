#pragma once
// The simplest skills: Init turns a full circle, RotateToYaw turns to a heading the short
// way, TiltToPitch looks up or down in 15 degree steps.

#include "hlsm/lowlevel/skill.h"

namespace hlsm {

inline constexpr int kNominalPitch = 30;  // degrees down: the pitch the agent walks at

// Four RotateLeft: a first look all around.
class InitSkill : public Skill {
 public:
  SkillStep act(const SkillContext& context) override;
  std::string name() const override { return "Init"; }

 private:
  int turns_ = 0;
};

// Turns to `yaw_quarters` (grid.h headings); passes when facing it.
class RotateToYawSkill : public Skill {
 public:
  explicit RotateToYawSkill(int yaw_quarters) : target_(((yaw_quarters % 4) + 4) % 4) {}
  SkillStep act(const SkillContext& context) override;
  std::string name() const override { return "RotateToYaw"; }

 private:
  int target_;
  int tries_ = 0;
};

// Tilts toward `pitch_degrees` (clamped to +-75) until within 7.5 degrees; stops where it
// is when a look fails (the simulator's -30..60 limit).
class TiltToPitchSkill : public Skill {
 public:
  explicit TiltToPitchSkill(int pitch_degrees);
  SkillStep act(const SkillContext& context) override;
  std::string name() const override { return "TiltToPitch"; }

 private:
  int target_;
  bool moved_ = false;
};

}  // namespace hlsm
