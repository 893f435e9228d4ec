#pragma once
// Teacher-forced measures of a subgoal model on a split's subgoal dataset
// (`hlsm subgoals eval`, docs/subgoal_model.md "Measures"): every rollout with each of its
// annotations' goals is one episode; each subgoal is predicted from the true history.

#include <cstddef>
#include <functional>
#include <vector>

#include "hlsm/nn/subgoal_model_file.h"
#include "hlsm/training/subgoal_trainer.h"

namespace hlsm {

struct SubgoalMetrics {
  std::size_t episodes = 0;
  std::size_t subgoals = 0;       // predictions (episodes x their subgoals)
  std::size_t with_argument = 0;  // of those, whose true type takes an argument (not Stop)
  std::size_t with_mask = 0;      // of those, whose true mask is non-empty
  double type_accuracy = 0.0;     // argmax type is the true type
  double arg_accuracy = 0.0;      // argmax argument given the true type, over with_argument
  double joint_accuracy = 0.0;    // type right and (Stop, or argument right)
  double plan_exact_match = 0.0;  // episodes whose every subgoal is jointly right
  double mask_target_mass = 0.0;  // refined mask's probability on the true target cells
};

using EvaluationProgress = std::function<void(std::size_t done, std::size_t total)>;

SubgoalMetrics evaluate_subgoal_model(SubgoalModelBundle& bundle,
                                      const std::vector<SubgoalRollout>& rollouts,
                                      const SubgoalAblation& ablation = {},
                                      const EvaluationProgress& progress = {});

// The model's input for `rollout` under `ablation` (history ablated: each example alone,
// with no history).
std::vector<SubgoalModelInput> ablated_inputs(const std::vector<SubgoalExample>& rollout,
                                              const SubgoalAblation& ablation);

}  // namespace hlsm
