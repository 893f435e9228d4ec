#include "hlsm/sim/replay/expert_plan.h"

#include "hlsm/core/error.h"
#include "hlsm/core/object_id.h"
#include "hlsm/sim/replay/expert_replay.h"
#include "hlsm/sim/world/episode_setup.h"
#include "hlsm/sim/world/world.h"

namespace hlsm {

namespace {

constexpr double kUnknownHalfExtent = 0.1;

// A target the replay's world does not hold (an earlier expert action failed here, so a
// slice was never cut): its type from the id, and its place from the whole it is cut
// from, else a small box at the id's position.
bool target_from_id(const World& world, const std::string& id, ExpertInteraction* step) {
  const auto parsed = try_parse_object_id(id);
  if (!parsed) {
    return false;
  }
  step->object_type = parsed->object_type();
  const int whole = parsed->is_slice() ? world.resolve(id.substr(0, id.rfind('|'))) : -1;
  step->box = whole >= 0 ? world.objects()[whole].box
                         : OrientedBox::axis_aligned(Vec3(parsed->x, parsed->y, parsed->z),
                                                     Vec3::Constant(kUnknownHalfExtent));
  return true;
}

}  // namespace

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
      if (target >= 0) {
        step.object_type = world.objects()[target].type;
        step.box = world.objects()[target].box;
      } else if (!target_from_id(world, action.object_id, &step)) {
        throw Error(trajectory.path.string() + ": low action " + std::to_string(i) + " targets '" +
                    action.object_id + "', which is not an objectId");
      }
      steps.push_back(std::move(step));
    }
    world.step(action);
  }
  return steps;
}

}  // namespace hlsm
