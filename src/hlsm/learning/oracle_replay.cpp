#include "hlsm/learning/oracle_replay.h"

#include <chrono>

#include "hlsm/sim/render/frame_images.h"
#include "hlsm/sim/replay/expert_replay.h"
#include "hlsm/sim/world/episode_setup.h"

namespace hlsm {

namespace {

MapFrame start_frame(const World& world) {
  const AgentState& a = world.agent();
  return MapFrame(a.x, a.y, a.z, a.rotation);
}

}  // namespace

OracleMapReplay::OracleMapReplay(const SceneAsset& asset, const Trajectory& trajectory,
                                 Renderer* renderer, VoxelMap* map)
    : world_(make_episode_world(asset, trajectory)),
      frame_(start_frame(world_)),
      tracker_(world_.agent().horizon),
      renderer_(renderer),
      map_(map),
      actions_(kInitTurns, Action::navigation(ActionType::kRotateLeft)) {
  for (const LowAction& low : trajectory.low_actions) {
    actions_.push_back(expert_action(low));
  }
}

void OracleMapReplay::observe() {
  frame_image_ = renderer_->render(world_);
  percept_ = Percept::from_labels(frame_image_.depth, frame_classes(world_, frame_image_),
                                  frame_image_.width, frame_image_.height);
  const auto start = std::chrono::steady_clock::now();
  map_->update(percept_, tracker_.camera());
  update_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

StepResult OracleMapReplay::step(std::size_t k) {
  StepResult r = world_.step(actions_[k]);
  tracker_.update(actions_[k].type, r.success);
  return r;
}

}  // namespace hlsm
