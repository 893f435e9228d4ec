#pragma once
// Training the subgoal model (reference §6, docs/subgoal_model.md "Training"): one rollout
// (an episode's subgoal examples, with one of its annotations' goal) per step, teacher-
// forced; the summed losses of subgoal_losses; Adam with the reference's learning rates,
// the language encoder fine-tuned at its own, warmed-up rate. Every random draw of step s
// (the rollout order, the annotation, dropout) is a function of the seed and s alone, so a
// run resumed from a checkpoint at step s continues exactly.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "hlsm/language/wordpiece.h"
#include "hlsm/learning/subgoal_example.h"
#include "hlsm/nn/subgoal_model_file.h"

namespace hlsm {

// One episode's subgoal examples, in order, with the goals (task_desc) of its annotations.
struct SubgoalRollout {
  std::vector<SubgoalExample> examples;
  std::vector<std::string> goals;
};

// The dataset's examples grouped into rollouts (consecutive examples of one trajectory),
// each given `goals[trajectory]`; throws hlsm::Error for a trajectory without goals.
std::vector<SubgoalRollout> make_subgoal_rollouts(
    const std::vector<SubgoalExample>& examples,
    const std::map<std::string, std::vector<std::string>>& goals);

struct SubgoalTrainerOptions {
  double learning_rate = 5e-5;                // the subgoal model's (reference)
  double language_learning_rate = 2e-5;       // the encoder's (reference), after warm-up
  std::int64_t language_warmup_steps = 3000;  // linear from 0 (reference: 30k of ~120k)
  double weight_decay = 1e-9;                 // reference
  int max_length = kDefaultMaxLength;
  std::uint64_t seed = 1;
};

struct SubgoalStep {
  double loss = 0.0, type = 0.0, argument = 0.0, mask = 0.0;
  int examples = 0;      // the rollout's subgoals
  double seconds = 0.0;  // wall time of the step
};

class SubgoalTrainer {
 public:
  // Trains `bundle` (its encoder pretrained or a user's, its model fresh or loaded) on
  // `rollouts`; throws hlsm::Error when there are none.
  SubgoalTrainer(SubgoalModelBundle bundle, std::vector<SubgoalRollout> rollouts,
                 const SubgoalTrainerOptions& options = {});

  SubgoalStep step();
  std::int64_t steps_done() const { return steps_done_; }
  std::size_t rollout_count() const { return rollouts_.size(); }
  SubgoalModelBundle& bundle() { return bundle_; }

  // The weights, Adam's moments and in __metadata__ the step, seed and sizes; atomic.
  void save_checkpoint(const std::filesystem::path& path) const;
  // Restores a save_checkpoint file; throws DataError naming the file and the tensor or
  // field (another shape, vocabulary size or seed) before anything is changed.
  void load_checkpoint(const std::filesystem::path& path);

 private:
  std::size_t rollout_of(std::int64_t step);
  void set_language_rate(std::int64_t step);

  SubgoalModelBundle bundle_;
  std::vector<SubgoalRollout> rollouts_;
  SubgoalTrainerOptions options_;
  WordPieceTokenizer tokenizer_;
  NamedTensors parameters_;
  std::unique_ptr<torch::optim::Adam> optimizer_;
  std::int64_t steps_done_ = 0;
  std::int64_t epoch_ = -1;
  std::vector<std::size_t> order_;
};

}  // namespace hlsm
