#pragma once
// HLSM's learned high level (paper §4.2, docs/subgoal_model.md): the goal instruction is
// encoded once per episode; each call samples the next subgoal's type and argument from
// the subgoal model on the agent's own map, inventory and passed subgoals, and lifts the
// refined 2D argument mask to 3D. The mask is refined again on the current map whenever
// the low level asks (while it explores, the map grows).

#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "hlsm/highlevel/high_level_controller.h"
#include "hlsm/nn/subgoal_model_file.h"

namespace hlsm {

class LearnedHighLevel : public HighLevelController {
 public:
  // `bundle` (in eval mode) must outlive this controller.
  LearnedHighLevel(SubgoalModelBundle* bundle, const std::string& instruction,
                   const SubgoalAblation& ablation = {});

  Subgoal next(const HighLevelInput& input, Rng& rng) override;
  std::vector<float> argument_mask(const Subgoal& subgoal, const VoxelMap& map) const override;
  void finished(const Subgoal& subgoal, bool passed) override;

 private:
  SubgoalModelBundle* bundle_;
  SubgoalAblation ablation_;
  torch::Tensor language_;        // [1, width]: the instruction's language vector
  torch::Tensor history_tensor_;  // [1, 9, 61, 61] at the last next()
  std::vector<std::pair<SubgoalType, int>> passed_;  // the history encoder's input
};

}  // namespace hlsm
