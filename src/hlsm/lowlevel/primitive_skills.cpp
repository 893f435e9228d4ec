#include "hlsm/lowlevel/primitive_skills.h"

#include <algorithm>
#include <cstdlib>

namespace hlsm {

SkillStep InitSkill::act(const SkillContext& /*context*/) {
  if (turns_ >= 4) {
    return SkillStep::pass();
  }
  ++turns_;
  return SkillStep::run(Action::navigation(ActionType::kRotateLeft));
}

SkillStep RotateToYawSkill::act(const SkillContext& context) {
  const int yaw = context.pose->yaw_quarters();
  if (yaw == target_) {
    return SkillStep::pass();
  }
  // Rotations cannot fail in ALFRED; the cap only guards against an environment where
  // they do.
  if (++tries_ > 4) {
    return SkillStep::fail(SkillFailure::kNavigation, "rotation does not turn the agent");
  }
  const int delta = (target_ - yaw + 4) % 4;
  return SkillStep::run(
      Action::navigation(delta == 3 ? ActionType::kRotateRight : ActionType::kRotateLeft));
}

TiltToPitchSkill::TiltToPitchSkill(int pitch_degrees)
    : target_(std::clamp(pitch_degrees, -75, 75)) {}

SkillStep TiltToPitchSkill::act(const SkillContext& context) {
  if (moved_ && !context.last_action_success) {
    return SkillStep::pass();  // stuck at the limit: as close as it gets
  }
  const int error = target_ - context.pose->pitch_degrees();
  if (std::abs(error) * 2 <= 15) {
    return SkillStep::pass();
  }
  moved_ = true;
  return SkillStep::run(
      Action::navigation(error > 0 ? ActionType::kLookDown : ActionType::kLookUp));
}

}  // namespace hlsm
