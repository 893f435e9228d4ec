#pragma once
// Oracle perception: the Percept straight from the simulator's ground-truth depth (every
// pixel trusted, as HLSM's ground-truth-depth ablation) and ground-truth segmentation (one
// class per pixel, probability 1).

#include "hlsm/perception/perception.h"

namespace hlsm {

class OraclePerception : public Perception {
 public:
  Percept perceive(const Observation& observation, int argument_class) override;
  bool needs_ground_truth_depth() const override { return true; }
  bool needs_ground_truth_segmentation() const override { return true; }
};

}  // namespace hlsm
