#pragma once
// GoFor: ask the interaction pose model where to stand, go there with GoTo (a new pose
// after 50 steps without arriving), then face the argument mask and tilt toward it. Tried
// (cell, yaw) pairs are remembered across retries of the subgoal.

#include <memory>
#include <vector>

#include "hlsm/lowlevel/interaction_pose.h"
#include "hlsm/lowlevel/skill.h"

namespace hlsm {

// The heading and pitch (multiple of 15, within the simulator's -30..60) that face the
// mask's centroid from `cell`, the camera 1.576 m above the floor.
InteractionPose face_mask(const Cell& cell, const std::vector<float>& argument_mask);

// Whether some voxel of the mask (at least half its peak) is within interaction reach
// (1.25 m horizontally) of the cell's centre.
inline constexpr double kInteractionReach = 1.25;
bool mask_in_reach(const Cell& cell, const std::vector<float>& argument_mask);

class GoForSkill : public Skill {
 public:
  static constexpr int kReplanSteps = 50;
  static constexpr int kMaxPoses = 4;

  GoForSkill(const std::vector<float>* argument_mask, SubgoalType type,
             const InteractionPoseModel* model, TriedPoses* tried);
  SkillStep act(const SkillContext& context) override;
  std::string name() const override { return "GoFor"; }

 private:
  enum class Phase { kSample, kGo, kRotate, kTilt };
  const std::vector<float>* mask_;
  SubgoalType type_;
  const InteractionPoseModel* model_;
  TriedPoses* tried_;
  Phase phase_ = Phase::kSample;
  InteractionPose pose_;  // the pose being gone for
  int poses_ = 0;
  bool forgot_tried_ = false;
  std::unique_ptr<Skill> child_;
  std::unique_ptr<Skill> rotate_;
};

}  // namespace hlsm
