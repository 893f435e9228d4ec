#pragma once
// The perception interface (docs/architecture.md): an observation in, the observation
// model's Percept out (per-pixel depth with its trust mask, and a sparse distribution over
// the 124 classes). The oracle reads the ground truth of HLSM's ablations; the learned
// segmentation and depth networks will stand behind the same interface.

#include <memory>
#include <string>

#include "hlsm/env/observation.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm {

class Perception {
 public:
  virtual ~Perception() = default;
  // `argument_class` is the current subgoal's argument (-1 for none): its pixels get the
  // depth confidence slack.
  virtual Percept perceive(const Observation& observation, int argument_class) = 0;
  // Which ground truth the environment must supply.
  virtual bool needs_ground_truth_depth() const = 0;
  virtual bool needs_ground_truth_segmentation() const = 0;
};

// "oracle" (ground-truth depth and segmentation), "oracle-depth" / "oracle-segmentation"
// (one of the two, the other learned), or "learned". Modes whose networks do not exist
// yet throw hlsm::Error saying so.
std::unique_ptr<Perception> make_perception(const std::string& mode);

}  // namespace hlsm
