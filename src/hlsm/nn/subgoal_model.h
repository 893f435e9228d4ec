#pragma once
// HLSM's high-level controller, the subgoal model (reference §3, paper §4.2): from the state
// (voxel map, inventory), the goal's language vector and the subgoals so far, P(type) and
// P(argument | type), and a LingUNet that refines the argument class's voxels into a mask.

#include <cstdint>
#include <random>
#include <vector>

#include <torch/torch.h>

#include "hlsm/learning/subgoal_example.h"
#include "hlsm/nn/lingunet.h"

namespace hlsm {

inline constexpr std::int64_t kNumSubgoalArguments = kNumClasses + 1;  // 0: no argument
inline constexpr double kArgumentMinProbability = 0.04;                // at or below: never sampled

struct SubgoalModelConfig {
  std::int64_t language_width = 256;  // the encoder's H (cpu_small; bert-base: 768)
  std::int64_t width = 128;           // state, language, history and predictor width
  std::int64_t history_layers = 2;
  std::int64_t history_heads = 8;
  std::int64_t history_feedforward = 128;
  double dropout = 0.1;
  LingUNetConfig lingunet;  // its context is `width` (the language vector)
};

// The paper's ablations of the high level's inputs, applied at inference to the model
// trained with all of them: an empty instruction, no subgoal history (neither the history
// encoder's sequence nor the history tensor), or no state vector (its input zeroed).
struct SubgoalAblation {
  bool language = false;
  bool history = false;
  bool state = false;
};

// A rollout of K consecutive subgoal examples of one episode as tensors (batch = 1 rollout).
// The history sequence is the subgoals before the first example, then the examples' targets
// but the last: the prediction for example j reads position first_position + j.
struct SubgoalModelInput {
  torch::Tensor state;          // [K, 248]: per-class max of the voxel data, then inventory
  torch::Tensor history_types;  // [N] int64
  torch::Tensor history_args;   // [N] int64, class + 1 (0: none)
  std::int64_t first_position = 0;
  torch::Tensor history_tensor;  // [K, 9, 61, 61]: past masks per type, max over z
  torch::Tensor affordances;     // [K, 7, 61, 61]
  torch::Tensor argument_grid;   // [K, 61, 61]: the target class's voxel data, max over z
  torch::Tensor types;           // [K] int64: the target types
  torch::Tensor args;            // [K] int64: the target arguments, class + 1
  torch::Tensor mask_target;     // [K, 61, 61]: sums to 1 where has_mask, else 0
  torch::Tensor has_mask;        // [K] bool
};

// A rollout's tensors (in the dataset's order). History tensors accumulate the masks of the
// given examples only, so a rollout should start at its episode's first subgoal.
SubgoalModelInput make_subgoal_input(const std::vector<SubgoalExample>& rollout);

struct SubgoalModelOutput {
  torch::Tensor type_logp;  // [K, 9]
  torch::Tensor arg_logp;   // [K, 9, 125]: log P(arg | type)
  torch::Tensor mask_logp;  // [K, 61, 61]: spatial log-softmax
};

struct SubgoalLosses {
  torch::Tensor type, argument, mask, total;
};

// Sinusoidal position encodings [length, width] (Vaswani et al. 2017).
torch::Tensor sinusoidal_positions(std::int64_t length, std::int64_t width);

// The subgoal-history encoder: type and argument embeddings plus positions after a learned
// start token, 2 post-LN transformer layers with a causal mask.
class SubgoalHistoryEncoderImpl : public torch::nn::Module {
 public:
  explicit SubgoalHistoryEncoderImpl(const SubgoalModelConfig& config);
  // types, args: [N] int64 -> [N + 1, width]; row k has seen the subgoals before k only.
  torch::Tensor forward(const torch::Tensor& types, const torch::Tensor& args);

  torch::nn::Linear type_embedding{nullptr};
  torch::nn::Linear arg_embedding{nullptr};
  torch::Tensor start_token;
  torch::nn::TransformerEncoder encoder{nullptr};
};
TORCH_MODULE(SubgoalHistoryEncoder);

// The dense predictor: [state, language, history] (384) -> type and argument logits.
class SubgoalPredictorImpl : public torch::nn::Module {
 public:
  explicit SubgoalPredictorImpl(std::int64_t width);
  // x: [K, 3 * width] -> log P(type) [K, 9] and log P(arg | type) [K, 9, 125].
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x);

  torch::nn::Linear l1{nullptr}, l2{nullptr}, l3{nullptr}, out{nullptr};
};
TORCH_MODULE(SubgoalPredictor);

class SubgoalModelImpl : public torch::nn::Module {
 public:
  explicit SubgoalModelImpl(const SubgoalModelConfig& config = {});

  // cls: the language encoder's [CLS] vector [1, language_width] (the caller runs and
  // fine-tunes the encoder). Teacher-forced: the mask refiner reads the target's proposal.
  SubgoalModelOutput forward(const SubgoalModelInput& input, const torch::Tensor& cls);
  // The parts: the 128-wide language vector [1, width] and the context [K, 3 * width].
  torch::Tensor language_vector(const torch::Tensor& cls);
  torch::Tensor context(const SubgoalModelInput& input, const torch::Tensor& language);
  // The refiner's 2D log-probabilities [K, 61, 61] for types [K] and argument grids.
  torch::Tensor refine_mask(const torch::Tensor& history_tensor, const torch::Tensor& types,
                            const torch::Tensor& argument_grid, const torch::Tensor& affordances,
                            const torch::Tensor& language);

  const SubgoalModelConfig& config() const { return config_; }

  torch::nn::Linear state_encoder{nullptr};
  torch::nn::Linear language_projection{nullptr};
  SubgoalHistoryEncoder history{nullptr};
  SubgoalPredictor predictor{nullptr};
  LingUNet mask_refiner{nullptr};

 private:
  SubgoalModelConfig config_;
};
TORCH_MODULE(SubgoalModel);

// The summed losses: NLL of the type, NLL of the argument given the true type (each a mean
// over the rollout) and the spatial cross-entropy of the mask (mean over examples with one).
SubgoalLosses subgoal_losses(const SubgoalModelOutput& output, const SubgoalModelInput& input);

// Inference sampling: a type from P(type) [9]; an argument from P(arg | type) [125] with the
// probabilities <= kArgumentMinProbability zeroed and the rest renormalised (argmax if none
// is above it).
int sample_subgoal_type(const torch::Tensor& type_probs, std::mt19937* rng);
int sample_subgoal_argument(const torch::Tensor& arg_probs, std::mt19937* rng);

// The argument class's voxel data [61, 61, 10] (the 3D proposal; all zero for cls < 0).
torch::Tensor argument_volume(const SparseVoxelMap& map, int cls);

// One inference step's subgoal: type, argument class (-1: none) and 3D mask (undefined when
// there is no argument).
struct SubgoalProposal {
  SubgoalType type = SubgoalType::kStop;
  int argument_class = -1;
  torch::Tensor mask;
};

// Samples the next subgoal for a one-example input (K = 1; its history the subgoals so far,
// its targets ignored) from `map`'s state, then refines and lifts its argument mask.
SubgoalProposal propose_subgoal(SubgoalModel& model, const SubgoalModelInput& input,
                                const torch::Tensor& cls, const SparseVoxelMap& map,
                                std::mt19937* rng);

// The 3D mask at inference: proposal_3d [61, 61, 10] (the argument class's voxel data) times
// P_2d [61, 61], divided by its maximum (all zero if the product is).
torch::Tensor lift_mask(const torch::Tensor& proposal_3d, const torch::Tensor& mask_logp_2d);

}  // namespace hlsm
