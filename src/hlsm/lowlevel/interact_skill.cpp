#include "hlsm/lowlevel/interact_skill.h"

#include <algorithm>
#include <numeric>

#include "hlsm/lowlevel/explore_skill.h"
#include "hlsm/lowlevel/go_for_skill.h"
#include "hlsm/lowlevel/interaction_mask.h"
#include "hlsm/lowlevel/primitive_skills.h"

namespace hlsm {

namespace {

float mask_sum(const std::vector<float>& mask) {
  return std::accumulate(mask.begin(), mask.end(), 0.0f);
}

}  // namespace

InteractSkill::InteractSkill(Subgoal subgoal, ArgumentMaskSource source,
                             const InteractionPoseModel* model, TriedPoses* tried)
    : subgoal_(std::move(subgoal)), source_(std::move(source)), model_(model), tried_(tried) {}

std::string InteractSkill::phase_name() const {
  switch (phase_) {
    case Phase::kStart:
    case Phase::kExplore:
      return "Explore";
    case Phase::kGoFor:
      return "GoFor";
    case Phase::kInteract:
    case Phase::kResult:
      return "Interact";
    case Phase::kTiltBack:
      return "TiltBack";
  }
  return "";
}

SkillStep InteractSkill::act(const SkillContext& context) {
  for (int guard = 0; guard < 8; ++guard) {
    switch (phase_) {
      case Phase::kStart:
        if (mask_sum(subgoal_.argument_mask) >= kFoundThreshold) {
          phase_ = Phase::kGoFor;
          break;
        }
        child_ = std::make_unique<ExploreSkill>([this](const VoxelMap& map) {
          std::vector<float> mask = source_(map);
          if (mask_sum(mask) < kFoundThreshold) {
            return false;
          }
          subgoal_.argument_mask = std::move(mask);
          return true;
        });
        phase_ = Phase::kExplore;
        break;
      case Phase::kExplore: {
        SkillStep step = run_child(&child_, context);
        if (step.running()) {
          return step;
        }
        if (step.status == SkillStatus::kFailed) {
          return step;
        }
        phase_ = Phase::kGoFor;
        break;
      }
      case Phase::kGoFor: {
        if (!child_) {
          child_ =
              std::make_unique<GoForSkill>(&subgoal_.argument_mask, subgoal_.type, model_, tried_);
        }
        SkillStep step = run_child(&child_, context);
        if (step.running()) {
          return step;
        }
        if (step.status == SkillStatus::kFailed) {
          return step;
        }
        phase_ = Phase::kInteract;
        break;
      }
      case Phase::kInteract: {
        // The map is freshest now, from the interaction pose.
        std::vector<float> fresh = source_(*context.map);
        if (mask_sum(fresh) >= kFoundThreshold) {
          subgoal_.argument_mask = std::move(fresh);
        }
        sent_mask_ = interaction_mask(subgoal_.argument_mask, *context.percept,
                                      subgoal_.argument_class, context.pose->camera());
        const auto action = interaction_action(subgoal_.type);
        if (!action || std::find(sent_mask_.begin(), sent_mask_.end(), 1) == sent_mask_.end()) {
          result_ = SkillStep::fail(SkillFailure::kInteraction, "empty interaction mask");
          sent_mask_.clear();
          phase_ = Phase::kTiltBack;
          child_ = std::make_unique<TiltToPitchSkill>(kNominalPitch);
          break;
        }
        BinaryMask mask;
        mask.width = context.percept->width;
        mask.height = context.percept->height;
        mask.pixels = sent_mask_;
        phase_ = Phase::kResult;
        return SkillStep::run(Action::with_mask(*action, std::move(mask)));
      }
      case Phase::kResult:
        result_ = context.last_action_success
                      ? SkillStep::pass()
                      : SkillStep::fail(SkillFailure::kInteraction, context.last_action_error);
        phase_ = Phase::kTiltBack;
        child_ = std::make_unique<TiltToPitchSkill>(kNominalPitch);
        break;
      case Phase::kTiltBack: {
        SkillStep step = run_child(&child_, context);
        if (step.running()) {
          return step;
        }
        return result_;
      }
    }
  }
  return SkillStep::fail(SkillFailure::kNavigation, "interaction skill makes no progress");
}

}  // namespace hlsm
