#include "hlsm/lowlevel/go_for_skill.h"

#include <algorithm>
#include <cmath>

#include "hlsm/lowlevel/go_to_skill.h"
#include "hlsm/lowlevel/primitive_skills.h"

namespace hlsm {

namespace {

constexpr double kCameraHeight = 1.576;

}  // namespace

InteractionPose face_mask(const Cell& cell, const std::vector<float>& argument_mask) {
  double sx = 0.0;
  double sy = 0.0;
  double sz = 0.0;
  double w = 0.0;
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      for (int z = 0; z < kMapZ; ++z) {
        const float m = argument_mask[VoxelMap::index(x, y, z)];
        if (m > 0.0f) {
          const Vec3 c = VoxelMap::voxel_center(x, y, z);
          sx += m * c.x();
          sy += m * c.y();
          sz += m * c.z();
          w += m;
        }
      }
    }
  }
  InteractionPose pose;
  pose.cell = cell;
  if (w <= 0.0) {
    return pose;
  }
  const Vec3 here = VoxelMap::voxel_center(cell.x, cell.y, 0);
  const double dx = sx / w - here.x();
  const double dy = sy / w - here.y();
  const double angle = std::atan2(dy, dx);
  pose.yaw_quarters = (static_cast<int>(std::lround(angle / (M_PI / 2.0))) + 4) % 4;
  const double down = std::atan2(kCameraHeight - sz / w, std::hypot(dx, dy)) * 180.0 / M_PI;
  pose.pitch_degrees = std::clamp(static_cast<int>(std::lround(down / 15.0)) * 15, -30, 60);
  return pose;
}

bool mask_in_reach(const Cell& cell, const std::vector<float>& argument_mask) {
  const Vec3 here = VoxelMap::voxel_center(cell.x, cell.y, 0);
  const float peak = *std::max_element(argument_mask.begin(), argument_mask.end());
  for (int x = std::max(0, cell.x - 5); x <= std::min(kMapX - 1, cell.x + 5); ++x) {
    for (int y = std::max(0, cell.y - 5); y <= std::min(kMapY - 1, cell.y + 5); ++y) {
      const Vec3 c = VoxelMap::voxel_center(x, y, 0);
      if (std::hypot(c.x() - here.x(), c.y() - here.y()) > kInteractionReach + 1e-9) {
        continue;
      }
      for (int z = 0; z < kMapZ; ++z) {
        if (peak > 0.0f && argument_mask[VoxelMap::index(x, y, z)] >= 0.5f * peak) {
          return true;
        }
      }
    }
  }
  return false;
}

GoForSkill::GoForSkill(const std::vector<float>* argument_mask, SubgoalType type,
                       const InteractionPoseModel* model, TriedPoses* tried)
    : mask_(argument_mask), type_(type), model_(model), tried_(tried) {}

SkillStep GoForSkill::act(const SkillContext& context) {
  for (int guard = 0; guard < 8; ++guard) {
    switch (phase_) {
      case Phase::kSample: {
        if (poses_ >= kMaxPoses) {
          return SkillStep::fail(
              SkillFailure::kNavigation,
              "no interaction pose reached after " + std::to_string(kMaxPoses) + " tries");
        }
        const std::vector<float> obstacles = context.obstacles();
        InteractionPoseQuery query;
        query.map = context.map;
        query.argument_mask = mask_;
        query.type = type_;
        query.agent = context.agent();
        query.obstacle = &obstacles;
        query.tried = tried_;
        auto pose = model_->sample(query, *context.rng);
        if (!pose && !forgot_tried_ && !tried_->empty()) {
          // Every pose was tried: start over rather than give up on the subgoal.
          tried_->clear();
          forgot_tried_ = true;
          pose = model_->sample(query, *context.rng);
        }
        if (!pose) {
          return SkillStep::fail(SkillFailure::kNavigation, "no interaction pose in reach");
        }
        ++poses_;
        pose_ = *pose;
        tried_->insert({pose_.cell, pose_.yaw_quarters});
        child_ = std::make_unique<GoToSkill>(goal_around(pose_.cell), kReplanSteps);
        phase_ = Phase::kGo;
        break;
      }
      case Phase::kGo: {
        SkillStep step = run_child(&child_, context);
        if (step.running()) {
          return step;
        }
        if (step.status == SkillStatus::kFailed) {
          phase_ = Phase::kSample;
          break;
        }
        // The planner may stop near the pose rather than on it (partial credit): face the
        // mask from where the agent is, if it is still within reach.
        const Cell here = context.agent();
        InteractionPose face = pose_;
        if (here != pose_.cell) {
          if (!mask_in_reach(here, *mask_)) {
            phase_ = Phase::kSample;
            break;
          }
          face = face_mask(here, *mask_);
          tried_->insert({face.cell, face.yaw_quarters});
        }
        child_ = std::make_unique<TiltToPitchSkill>(face.pitch_degrees);
        rotate_ = std::make_unique<RotateToYawSkill>(face.yaw_quarters);
        phase_ = Phase::kRotate;
        break;
      }
      case Phase::kRotate: {
        SkillStep step = run_child(&rotate_, context);
        if (step.running()) {
          return step;
        }
        phase_ = Phase::kTilt;
        break;
      }
      case Phase::kTilt: {
        SkillStep step = run_child(&child_, context);
        if (step.running()) {
          return step;
        }
        return SkillStep::pass();
      }
    }
  }
  return SkillStep::fail(SkillFailure::kNavigation, "interaction poses are all at the agent");
}

}  // namespace hlsm
