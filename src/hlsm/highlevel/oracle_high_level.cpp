#include "hlsm/highlevel/oracle_high_level.h"

#include "hlsm/mapping/object_voxels.h"

namespace hlsm {

OracleHighLevel::OracleHighLevel(std::vector<OracleStep> steps, const MapFrame& frame)
    : steps_(std::move(steps)), frame_(frame) {}

Subgoal OracleHighLevel::next(const HighLevelInput& input, Rng& /*rng*/) {
  Subgoal subgoal;
  if (done_ >= static_cast<int>(steps_.size())) {
    subgoal.type = SubgoalType::kStop;
    return subgoal;
  }
  subgoal.type = steps_[done_].type;
  subgoal.argument_class = steps_[done_].argument_class;
  subgoal.argument_mask = argument_mask(subgoal, *input.map);
  return subgoal;
}

std::vector<float> OracleHighLevel::argument_mask(const Subgoal& subgoal,
                                                  const VoxelMap& map) const {
  std::vector<float> mask;
  if (done_ >= static_cast<int>(steps_.size()) || subgoal.type == SubgoalType::kStop) {
    return mask;
  }
  const OracleStep& step = steps_[done_];
  const std::vector<int> voxels =
      class_voxels_near_box(map, frame_, step.target_box, step.argument_class);
  if (voxels.empty()) {
    return mask;
  }
  // Voxels that overlap the target count fully; those merely near it (within 0.5 m, the
  // reach of target_recall) count less, so that poses are chosen for the object itself
  // whenever the map has it.
  mask.assign(kNumVoxels, 0.0f);
  for (const int v : voxels) {
    mask[v] = kNearVoxelWeight;
  }
  for (const int v : class_voxels_near_box(map, frame_, step.target_box, step.argument_class,
                                           kOverlappingVoxelReach)) {
    mask[v] = 1.0f;
  }
  return mask;
}

void OracleHighLevel::finished(const Subgoal& /*subgoal*/, bool passed) {
  if (passed && done_ < static_cast<int>(steps_.size())) {
    ++done_;
  }
}

}  // namespace hlsm
