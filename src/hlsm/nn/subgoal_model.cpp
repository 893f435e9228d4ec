#include "hlsm/nn/subgoal_model.h"

#include <cmath>
#include <limits>

namespace hlsm {

namespace {

constexpr double kLeakySlope = 0.01;

torch::Tensor leaky(const torch::Tensor& x) {
  return torch::leaky_relu(x, kLeakySlope);
}

// Additive causal mask [T, T]: 0 on and below the diagonal, -inf above.
torch::Tensor causal_mask(std::int64_t length) {
  return torch::full({length, length}, -std::numeric_limits<float>::infinity()).triu(1);
}

// One probability vector's sample (std::discrete_distribution normalises the weights).
int sample_index(const torch::Tensor& weights, std::mt19937* rng) {
  const torch::Tensor w = weights.detach().to(torch::kDouble).contiguous();
  const double* p = w.data_ptr<double>();
  std::discrete_distribution<int> distribution(p, p + w.numel());
  return distribution(*rng);
}

}  // namespace

torch::Tensor sinusoidal_positions(std::int64_t length, std::int64_t width) {
  const torch::Tensor position = torch::arange(length, torch::kFloat).unsqueeze(1);
  const torch::Tensor rate =
      torch::exp(torch::arange(0, width, 2, torch::kFloat) * (-std::log(10000.0) / width));
  torch::Tensor encoding = torch::zeros({length, width});
  encoding.index_put_({torch::indexing::Slice(), torch::indexing::Slice(0, width, 2)},
                      torch::sin(position * rate));
  encoding.index_put_({torch::indexing::Slice(), torch::indexing::Slice(1, width, 2)},
                      torch::cos(position * rate).narrow(1, 0, width / 2));
  return encoding;
}

SubgoalHistoryEncoderImpl::SubgoalHistoryEncoderImpl(const SubgoalModelConfig& config) {
  type_embedding =
      register_module("type_embedding", torch::nn::Linear(kNumSubgoalTypes, config.width));
  arg_embedding =
      register_module("arg_embedding", torch::nn::Linear(kNumSubgoalArguments, config.width));
  start_token = register_parameter("start_token", torch::randn({1, config.width}) * 0.02);
  const auto layer = torch::nn::TransformerEncoderLayerOptions(config.width, config.history_heads)
                         .dim_feedforward(config.history_feedforward)
                         .dropout(config.dropout)
                         .activation(std::function<torch::Tensor(const torch::Tensor&)>(leaky));
  encoder = register_module("encoder",
                            torch::nn::TransformerEncoder(torch::nn::TransformerEncoderOptions(
                                torch::nn::TransformerEncoderLayer(layer), config.history_layers)));
}

torch::Tensor SubgoalHistoryEncoderImpl::forward(const torch::Tensor& types,
                                                 const torch::Tensor& args) {
  torch::Tensor x = start_token;
  if (types.numel() > 0) {
    const torch::Tensor type_hot = torch::one_hot(types, kNumSubgoalTypes).to(torch::kFloat);
    const torch::Tensor arg_hot = torch::one_hot(args, kNumSubgoalArguments).to(torch::kFloat);
    x = torch::cat({x, type_embedding(type_hot) + arg_embedding(arg_hot)}, 0);
  }
  const std::int64_t length = x.size(0);
  x = x + sinusoidal_positions(length, x.size(1));
  // [T, 1, width]: LibTorch's transformer reads sequence-first.
  return encoder(x.unsqueeze(1), causal_mask(length)).squeeze(1);
}

SubgoalPredictorImpl::SubgoalPredictorImpl(std::int64_t width)
    : l1(register_module("l1", torch::nn::Linear(3 * width, width))),
      l2(register_module("l2", torch::nn::Linear(width, width))),
      l3(register_module("l3", torch::nn::Linear(2 * width, width))),
      out(register_module(
          "out", torch::nn::Linear(3 * width, kNumSubgoalTypes * (1 + kNumSubgoalArguments)))) {}

std::pair<torch::Tensor, torch::Tensor> SubgoalPredictorImpl::forward(const torch::Tensor& x) {
  const torch::Tensor x1 = leaky(l1(x));
  const torch::Tensor x2 = leaky(l2(x1));
  const torch::Tensor x3 = leaky(l3(torch::cat({x1, x2}, 1)));
  const torch::Tensor y = out(torch::cat({x1, x2, x3}, 1));
  const torch::Tensor type_logp = torch::log_softmax(y.narrow(1, 0, kNumSubgoalTypes), 1);
  const torch::Tensor arg_logits =
      y.narrow(1, kNumSubgoalTypes, kNumSubgoalTypes * kNumSubgoalArguments)
          .reshape({-1, kNumSubgoalTypes, kNumSubgoalArguments});
  return {type_logp, torch::log_softmax(arg_logits, 2)};
}

SubgoalModelImpl::SubgoalModelImpl(const SubgoalModelConfig& config) : config_(config) {
  state_encoder =
      register_module("state_encoder", torch::nn::Linear(2 * kNumClasses, config.width));
  language_projection = register_module("language_projection",
                                        torch::nn::Linear(config.language_width, config.width));
  history = register_module("history", SubgoalHistoryEncoder(config));
  predictor = register_module("predictor", SubgoalPredictor(config.width));
  config_.lingunet.context = config.width;
  mask_refiner = register_module("mask_refiner", LingUNet(config_.lingunet));
}

torch::Tensor SubgoalModelImpl::language_vector(const torch::Tensor& cls) {
  return language_projection(cls.view({1, -1}));
}

torch::Tensor SubgoalModelImpl::context(const SubgoalModelInput& input,
                                        const torch::Tensor& language) {
  const std::int64_t k = input.state.size(0);
  const torch::Tensor state = state_encoder(input.state);
  const torch::Tensor seen = history(input.history_types, input.history_args);
  TORCH_CHECK(input.first_position + k <= seen.size(0), "SubgoalModel: history too short");
  const torch::Tensor history_rows = seen.narrow(0, input.first_position, k);
  return torch::cat({state, language.expand({k, language.size(1)}), history_rows}, 1);
}

torch::Tensor SubgoalModelImpl::refine_mask(const torch::Tensor& history_tensor,
                                            const torch::Tensor& types,
                                            const torch::Tensor& argument_grid,
                                            const torch::Tensor& affordances,
                                            const torch::Tensor& language) {
  const torch::Tensor type_hot = torch::one_hot(types, kNumSubgoalTypes).to(torch::kFloat);
  const torch::Tensor proposal = type_hot.unsqueeze(2).unsqueeze(3) * argument_grid.unsqueeze(1);
  const torch::Tensor x = torch::cat({history_tensor, proposal, affordances}, 1);
  const torch::Tensor logits = mask_refiner(x, language).squeeze(1);
  return spatial_log_softmax(logits);
}

SubgoalModelOutput SubgoalModelImpl::forward(const SubgoalModelInput& input,
                                             const torch::Tensor& cls) {
  const torch::Tensor language = language_vector(cls);
  auto [type_logp, arg_logp] = predictor(context(input, language));
  torch::Tensor mask_logp = refine_mask(input.history_tensor, input.types, input.argument_grid,
                                        input.affordances, language);
  return {type_logp, arg_logp, mask_logp};
}

SubgoalLosses subgoal_losses(const SubgoalModelOutput& output, const SubgoalModelInput& input) {
  SubgoalLosses losses;
  losses.type = torch::nll_loss(output.type_logp, input.types);
  const torch::Tensor given_type =
      output.arg_logp.gather(1, input.types.view({-1, 1, 1}).expand({-1, 1, kNumSubgoalArguments}))
          .squeeze(1);
  losses.argument = torch::nll_loss(given_type, input.args);
  const torch::Tensor with_mask = input.has_mask.to(torch::kFloat);
  const torch::Tensor per_example = -(input.mask_target * output.mask_logp).sum({1, 2});
  losses.mask = (per_example * with_mask).sum() / with_mask.sum().clamp_min(1.0);
  losses.total = losses.type + losses.argument + losses.mask;
  return losses;
}

int sample_subgoal_type(const torch::Tensor& type_probs, std::mt19937* rng) {
  return sample_index(type_probs, rng);
}

int sample_subgoal_argument(const torch::Tensor& arg_probs, std::mt19937* rng) {
  const torch::Tensor kept = arg_probs.detach() * (arg_probs.detach() > kArgumentMinProbability);
  if (kept.sum().item<double>() <= 0.0) {
    return static_cast<int>(arg_probs.argmax().item<int64_t>());
  }
  return sample_index(kept, rng);
}

torch::Tensor lift_mask(const torch::Tensor& proposal_3d, const torch::Tensor& mask_logp_2d) {
  const torch::Tensor mask = proposal_3d * mask_logp_2d.exp().unsqueeze(2);
  const double peak = mask.max().item<double>();
  return peak > 0.0 ? mask / peak : torch::zeros_like(mask);
}

torch::Tensor argument_volume(const SparseVoxelMap& map, int cls) {
  torch::Tensor volume = torch::zeros({kMapX, kMapY, kMapZ});
  float* v = volume.data_ptr<float>();  // VoxelMap::index order
  for (std::size_t i = 0; i < map.voxels.size(); ++i) {
    for (std::uint32_t j = map.offsets[i]; j < map.offsets[i + 1]; ++j) {
      if (map.classes[j] == cls) {
        v[map.voxels[i]] = map.values[j];
      }
    }
  }
  return volume;
}

SubgoalProposal propose_subgoal(SubgoalModel& model, const SubgoalModelInput& input,
                                const torch::Tensor& cls, const SparseVoxelMap& map,
                                std::mt19937* rng) {
  TORCH_CHECK(input.state.size(0) == 1, "propose_subgoal: one example at a time");
  torch::NoGradGuard no_grad;
  const torch::Tensor language = model->language_vector(cls);
  auto [type_logp, arg_logp] = model->predictor(model->context(input, language));
  SubgoalProposal proposal;
  const int type = sample_subgoal_type(type_logp[0].exp(), rng);
  proposal.type = static_cast<SubgoalType>(type);
  proposal.argument_class = sample_subgoal_argument(arg_logp[0][type].exp(), rng) - 1;
  if (proposal.argument_class < 0) {
    return proposal;
  }
  const torch::Tensor volume = argument_volume(map, proposal.argument_class);
  const torch::Tensor mask_logp = model->refine_mask(
      input.history_tensor, torch::tensor({static_cast<std::int64_t>(type)}, torch::kLong),
      volume.amax(2).unsqueeze(0), input.affordances, language);
  proposal.mask = lift_mask(volume, mask_logp[0]);
  return proposal;
}

}  // namespace hlsm
