#include "hlsm/sim/expert_plan.h"

#include "hlsm/core/error.h"
#include "hlsm/sim/episode_setup.h"
#include "hlsm/sim/expert_replay.h"
#include "hlsm/sim/world.h"

namespace hlsm {

std::vector<ExpertInteraction> expert_interactions(const SceneAsset& asset,
                                                   const Trajectory& trajectory) {
  if (!trajectory.has_plan()) {
    throw Error(trajectory.path.string() + " has no expert plan (test split)");
  }
  World world = make_episode_world(asset, trajectory);
  std::vector<ExpertInteraction> steps;
  for (std::size_t i = 0; i < trajectory.low_actions.size(); ++i) {
    const Action action = expert_action(trajectory.low_actions[i]);
    if (is_interaction(action.type)) {
      ExpertInteraction step;
      step.low_action = static_cast<int>(i);
      step.action = action.type;
      step.object_id = action.object_id;
      const int target = world.resolve(action.object_id);
      if (target < 0) {
        throw Error(trajectory.path.string() + ": low action " + std::to_string(i) + " targets '" +
                    action.object_id + "', which the scene does not hold");
      }
      step.object_type = world.objects()[target].type;
      step.box = world.objects()[target].box;
      steps.push_back(std::move(step));
    }
    world.step(action);
  }
  return steps;
}

}  // namespace hlsm
