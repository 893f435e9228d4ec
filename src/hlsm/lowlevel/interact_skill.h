#pragma once
// The skill every interaction subgoal runs: Explore until the map holds the argument, GoFor
// an interaction pose, send the interaction with the first-person mask made from the 3D
// argument mask (not sent, and the skill fails, if the mask is empty), tilt back to the
// nominal pitch, and pass or fail by the environment's answer.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hlsm/lowlevel/interaction_pose.h"
#include "hlsm/lowlevel/skill.h"
#include "hlsm/mapping/subgoal.h"

namespace hlsm {

// The subgoal's argument mask on the current map (the high level's, asked again as the
// map grows).
using ArgumentMaskSource = std::function<std::vector<float>(const VoxelMap&)>;

class InteractSkill : public Skill {
 public:
  // Explore stops once the argument mask holds this much (the reference's 0.3).
  static constexpr float kFoundThreshold = 0.3f;

  InteractSkill(Subgoal subgoal, ArgumentMaskSource source, const InteractionPoseModel* model,
                TriedPoses* tried);
  SkillStep act(const SkillContext& context) override;
  std::string name() const override { return "Interact"; }

  // "Explore", "GoFor", "Interact" or "TiltBack": where the skill is, for failure analysis.
  std::string phase_name() const;
  const Subgoal& subgoal() const { return subgoal_; }
  // The mask of the interaction action last sent (300x300), for the inventory update.
  const std::vector<std::uint8_t>& sent_mask() const { return sent_mask_; }

 private:
  enum class Phase { kStart, kExplore, kGoFor, kInteract, kResult, kTiltBack };
  Subgoal subgoal_;
  ArgumentMaskSource source_;
  const InteractionPoseModel* model_;
  TriedPoses* tried_;
  Phase phase_ = Phase::kStart;
  std::unique_ptr<Skill> child_;
  SkillStep result_;
  std::vector<std::uint8_t> sent_mask_;
};

}  // namespace hlsm
