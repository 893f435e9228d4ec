#include "hlsm/training/subgoal_trainer.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>

#include "hlsm/core/error.h"
#include "hlsm/nn/parameter_file.h"

namespace hlsm {
namespace {

constexpr const char* kCheckpointFormat = "hlsm-subgoal-checkpoint-1";

std::mt19937_64 step_rng(std::uint64_t seed, std::uint64_t stream, std::int64_t step) {
  std::seed_seq seq{seed, stream, static_cast<std::uint64_t>(step)};
  return std::mt19937_64(seq);
}

}  // namespace

std::vector<SubgoalRollout> make_subgoal_rollouts(
    const std::vector<SubgoalExample>& examples,
    const std::map<std::string, std::vector<std::string>>& goals) {
  std::vector<SubgoalRollout> rollouts;
  for (const SubgoalExample& e : examples) {
    if (rollouts.empty() || rollouts.back().examples.front().trajectory != e.trajectory ||
        e.subgoal_index == 0) {
      const auto it = goals.find(e.trajectory);
      if (it == goals.end() || it->second.empty()) {
        throw Error("trajectory " + e.trajectory + " of the subgoal dataset has no goal text");
      }
      rollouts.push_back({{}, it->second});
    }
    rollouts.back().examples.push_back(e);
  }
  return rollouts;
}

SubgoalTrainer::SubgoalTrainer(SubgoalModelBundle bundle, std::vector<SubgoalRollout> rollouts,
                               const SubgoalTrainerOptions& options)
    : bundle_(std::move(bundle)),
      rollouts_(std::move(rollouts)),
      options_(options),
      tokenizer_(bundle_.vocabulary) {
  if (rollouts_.empty()) {
    throw Error("SubgoalTrainer: no rollouts to train on");
  }
  const NamedTensors language = prefixed_parameters(*bundle_.encoder.ptr(), "bert.");
  const NamedTensors model = prefixed_parameters(*bundle_.model.ptr(), "subgoal.");
  std::vector<torch::Tensor> model_params, language_params;
  for (const auto& [name, p] : model) {
    model_params.push_back(p);
  }
  for (const auto& [name, p] : language) {
    language_params.push_back(p);
  }
  // Model first: adam_step() reads the first parameter's state.
  parameters_ = model;
  parameters_.insert(parameters_.end(), language.begin(), language.end());
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(
      model_params,
      std::make_unique<torch::optim::AdamOptions>(
          torch::optim::AdamOptions(options.learning_rate).weight_decay(options.weight_decay)));
  groups.emplace_back(language_params,
                      std::make_unique<torch::optim::AdamOptions>(
                          torch::optim::AdamOptions(0.0).weight_decay(options.weight_decay)));
  optimizer_ = std::make_unique<torch::optim::Adam>(
      std::move(groups), torch::optim::AdamOptions(options.learning_rate));
}

std::size_t SubgoalTrainer::rollout_of(std::int64_t step) {
  const auto n = static_cast<std::int64_t>(rollouts_.size());
  const std::int64_t epoch = step / n;
  if (epoch != epoch_) {
    order_.resize(rollouts_.size());
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    std::mt19937_64 rng = step_rng(options_.seed, 0, epoch);
    std::shuffle(order_.begin(), order_.end(), rng);
    epoch_ = epoch;
  }
  return order_[static_cast<std::size_t>(step % n)];
}

void SubgoalTrainer::set_language_rate(std::int64_t step) {
  const double warm =
      options_.language_warmup_steps > 0
          ? std::min(1.0, static_cast<double>(step + 1) / options_.language_warmup_steps)
          : 1.0;
  static_cast<torch::optim::AdamOptions&>(optimizer_->param_groups()[1].options())
      .lr(options_.language_learning_rate * warm);
}

SubgoalStep SubgoalTrainer::step() {
  const auto start = std::chrono::steady_clock::now();
  const std::int64_t s = steps_done_;
  const SubgoalRollout& rollout = rollouts_[rollout_of(s)];
  std::mt19937_64 rng = step_rng(options_.seed, 1, s);
  const std::string& goal =
      rollout.goals[std::uniform_int_distribution<std::size_t>(0, rollout.goals.size() - 1)(rng)];
  const SubgoalModelInput input = make_subgoal_input(rollout.examples);
  const auto [ids, mask] = encode_goal(tokenizer_, goal, options_.max_length);
  torch::manual_seed(options_.seed * 1000003ULL + static_cast<std::uint64_t>(s));
  bundle_.encoder->train();
  bundle_.model->train();
  set_language_rate(s);
  optimizer_->zero_grad();
  const torch::Tensor cls = bundle_.encoder->forward(ids, mask).cls;
  const SubgoalLosses losses = subgoal_losses(bundle_.model->forward(input, cls), input);
  losses.total.backward();
  optimizer_->step();
  ++steps_done_;
  SubgoalStep out;
  out.loss = losses.total.item<double>();
  out.type = losses.type.item<double>();
  out.argument = losses.argument.item<double>();
  out.mask = losses.mask.item<double>();
  out.examples = static_cast<int>(rollout.examples.size());
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

void SubgoalTrainer::save_checkpoint(const std::filesystem::path& path) const {
  std::map<std::string, std::string> metadata = bundle_.metadata();
  metadata["format"] = kCheckpointFormat;
  metadata["step"] = std::to_string(steps_done_);
  metadata["seed"] = std::to_string(options_.seed);
  save_parameters(path, parameters_, metadata, optimizer_.get());
}

void SubgoalTrainer::load_checkpoint(const std::filesystem::path& path) {
  const SafeTensorsFile file = SafeTensorsFile::load(path);
  check_parameters(file, parameters_);
  expect_metadata(file, "vocab_size", bundle_.language_config.vocab_size);
  expect_metadata(file, "seed", static_cast<std::int64_t>(options_.seed));
  const std::int64_t step = metadata_int(file, "step");
  load_parameters(file, parameters_, optimizer_.get());
  steps_done_ = step;
  epoch_ = -1;
}

}  // namespace hlsm
