// The subgoal model (reference §3): shapes, the history's causal mask, the argument sampling
// rule, the example converter, and a tiny configuration overfitting synthetic rollouts.

#include "hlsm/nn/subgoal_model.h"

#include <chrono>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "hlsm/nn/bert_encoder.h"

#include "bert_fixtures.h"

namespace hlsm {
namespace {

using testing::max_abs_diff;
using testing::TorchTest;

constexpr std::int64_t kLanguageWidth = 16;

// A small configuration: the language width of the tiny BERT, everything else as HLSM's.
SubgoalModelConfig test_config() {
  SubgoalModelConfig config;
  config.language_width = kLanguageWidth;
  return config;
}

// A synthetic rollout of k examples: random states, maps and targets, one argument per
// example in a random block of cells.
SubgoalModelInput synthetic_input(std::int64_t k, std::int64_t history = 0) {
  SubgoalModelInput in;
  in.state = torch::rand({k, 2 * kNumClasses});
  in.types = torch::randint(kNumSubgoalTypes, {k}, torch::kLong);
  in.args = torch::randint(1, kNumSubgoalArguments, {k}, torch::kLong);
  in.history_types = torch::cat(
      {torch::randint(kNumSubgoalTypes, {history}, torch::kLong), in.types.narrow(0, 0, k - 1)});
  in.history_args = torch::cat(
      {torch::randint(kNumSubgoalArguments, {history}, torch::kLong), in.args.narrow(0, 0, k - 1)});
  in.first_position = history;
  in.history_tensor = torch::rand({k, kNumSubgoalTypes, kMapX, kMapY}).gt(0.95).to(torch::kFloat);
  in.affordances = torch::rand({k, kNumAffordances, kMapX, kMapY});
  in.argument_grid = torch::zeros({k, kMapX, kMapY});
  in.mask_target = torch::zeros({k, kMapX, kMapY});
  for (std::int64_t j = 0; j < k; ++j) {
    const std::int64_t x = torch::randint(kMapX - 4, {1}).item<std::int64_t>();
    const std::int64_t y = torch::randint(kMapY - 4, {1}).item<std::int64_t>();
    in.argument_grid[j].narrow(0, x, 4).narrow(1, y, 4).fill_(1.0);
    in.mask_target[j].narrow(0, x + 1, 2).narrow(1, y + 1, 2).fill_(0.25);
  }
  in.has_mask = torch::ones({k}, torch::kBool);
  return in;
}

using SubgoalModelTest = TorchTest;
using LingUNetTest = TorchTest;

TEST_F(LingUNetTest, ShapesAndNormalisedOutput) {
  LingUNet net;
  const torch::Tensor x = torch::rand({3, 25, kMapX, kMapY});
  const torch::Tensor logits = net(x, torch::rand({1, 128}));
  EXPECT_EQ(logits.sizes(), (std::vector<std::int64_t>{3, 1, kMapX, kMapY}));
  const torch::Tensor logp = spatial_log_softmax(logits.squeeze(1));
  EXPECT_NEAR(logp[1].exp().sum().item<double>(), 1.0, 1e-4);
  // Per-example language vectors give per-example filters.
  EXPECT_EQ(net(x, torch::rand({3, 128})).sizes(), logits.sizes());
}

TEST_F(SubgoalModelTest, ShapesOfEveryPart) {
  SubgoalModel model(test_config());
  const SubgoalModelInput in = synthetic_input(5, 2);
  const torch::Tensor cls = torch::rand({1, kLanguageWidth});
  const torch::Tensor language = model->language_vector(cls);
  EXPECT_EQ(language.sizes(), (std::vector<std::int64_t>{1, 128}));
  EXPECT_EQ(model->history(in.history_types, in.history_args).sizes(),
            (std::vector<std::int64_t>{7, 128}));
  EXPECT_EQ(model->context(in, language).sizes(), (std::vector<std::int64_t>{5, 384}));
  const SubgoalModelOutput out = model(in, cls);
  EXPECT_EQ(out.type_logp.sizes(), (std::vector<std::int64_t>{5, 9}));
  EXPECT_EQ(out.arg_logp.sizes(), (std::vector<std::int64_t>{5, 9, 125}));
  EXPECT_EQ(out.mask_logp.sizes(), (std::vector<std::int64_t>{5, kMapX, kMapY}));
  EXPECT_NEAR(out.arg_logp[2][4].exp().sum().item<double>(), 1.0, 1e-4);
  const SubgoalLosses losses = subgoal_losses(out, in);
  EXPECT_TRUE(std::isfinite(losses.total.item<double>()));
  // An empty history is the start token alone.
  EXPECT_EQ(
      model->history(torch::zeros({0}, torch::kLong), torch::zeros({0}, torch::kLong)).sizes(),
      (std::vector<std::int64_t>{1, 128}));
}

TEST_F(SubgoalModelTest, HistoryIsCausal) {
  SubgoalModel model(test_config());
  model->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor types = torch::tensor({1, 2, 3, 4, 5}, torch::kLong);
  const torch::Tensor args = torch::tensor({10, 20, 30, 40, 50}, torch::kLong);
  const torch::Tensor before = model->history(types, args);
  // Subgoal k = 3's input changes: rows 0..3 (which have seen subgoals < 3 only) do not.
  torch::Tensor types2 = types.clone(), args2 = args.clone();
  types2[3] = 8;
  args2[3] = 99;
  const torch::Tensor after = model->history(types2, args2);
  EXPECT_LT(max_abs_diff(before.narrow(0, 0, 4), after.narrow(0, 0, 4)), 1e-6);
  EXPECT_GT(max_abs_diff(before.narrow(0, 4, 2), after.narrow(0, 4, 2)), 1e-4);
}

TEST_F(SubgoalModelTest, ArgumentSamplingSkipsSmallProbabilities) {
  torch::Tensor probs = torch::zeros({kNumSubgoalArguments});
  probs[3] = 0.04;  // at the threshold: never
  probs[7] = 0.03;
  probs[10] = 0.5;
  probs[20] = 0.43;
  std::mt19937 rng(7);
  std::set<int> seen;
  std::vector<int> first;
  for (int i = 0; i < 2000; ++i) {
    const int a = sample_subgoal_argument(probs, &rng);
    seen.insert(a);
    if (i < 50)
      first.push_back(a);
  }
  EXPECT_EQ(seen, (std::set<int>{10, 20}));
  std::mt19937 again(7);
  for (int a : first)
    EXPECT_EQ(sample_subgoal_argument(probs, &again), a);
  // None above the threshold: the argmax.
  torch::Tensor flat = torch::full({kNumSubgoalArguments}, 1.0 / kNumSubgoalArguments);
  flat[42] = 0.03;
  EXPECT_EQ(sample_subgoal_argument(flat, &rng), 42);
  torch::Tensor types = torch::zeros({kNumSubgoalTypes});
  types[4] = 1.0;
  EXPECT_EQ(sample_subgoal_type(types, &rng), 4);
}

TEST_F(SubgoalModelTest, LiftedMaskPeaksAtOne) {
  torch::Tensor proposal = torch::zeros({kMapX, kMapY, kMapZ});
  proposal[5][6][2] = 1.0;
  proposal[7][8][3] = 0.5;
  const torch::Tensor logp = spatial_log_softmax(torch::rand({1, kMapX, kMapY}))[0];
  const torch::Tensor mask = lift_mask(proposal, logp);
  EXPECT_NEAR(mask.max().item<double>(), 1.0, 1e-6);
  EXPECT_EQ(mask.gt(0).sum().item<std::int64_t>(), 2);
  EXPECT_EQ(lift_mask(torch::zeros({kMapX, kMapY, kMapZ}), logp).sum().item<double>(), 0.0);
}

TEST_F(SubgoalModelTest, PredictionAtKIgnoresLaterSubgoals) {
  SubgoalModel model(test_config());
  model->eval();
  torch::NoGradGuard no_grad;
  const SubgoalModelInput in = synthetic_input(6, 1);
  const torch::Tensor cls = torch::rand({1, kLanguageWidth});
  const SubgoalModelOutput before = model(in, cls);
  // Subgoal k + 1 = 3 (history position 1 + 3) changes: predictions 0..3 stay.
  SubgoalModelInput changed = in;
  changed.history_types = in.history_types.clone();
  changed.history_args = in.history_args.clone();
  changed.history_types[4] = (in.history_types[4].item<std::int64_t>() + 1) % kNumSubgoalTypes;
  changed.history_args[4] = (in.history_args[4].item<std::int64_t>() + 7) % kNumSubgoalArguments;
  const SubgoalModelOutput after = model(changed, cls);
  EXPECT_LT(max_abs_diff(before.arg_logp.narrow(0, 0, 4), after.arg_logp.narrow(0, 0, 4)), 1e-6);
  EXPECT_GT(max_abs_diff(before.arg_logp.narrow(0, 4, 2), after.arg_logp.narrow(0, 4, 2)), 1e-6);
}

// A tiny configuration without dropout fits two synthetic rollouts of 4 subgoals: the summed
// loss starts near ln 9 + ln 125 + ln 3721 = 15.2 and its floor is the mask's ln 4 = 1.39.
TEST_F(SubgoalModelTest, TinyModelOverfitsSyntheticRollouts) {
  SubgoalModel model(testing::tiny_subgoal_config(kLanguageWidth));
  const std::vector<SubgoalModelInput> data = {synthetic_input(4), synthetic_input(4)};
  const std::vector<torch::Tensor> goals = {torch::rand({1, kLanguageWidth}),
                                            torch::rand({1, kLanguageWidth})};
  torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(1e-2));
  constexpr int kSteps = 150;
  double first = 0.0, last = 0.0;
  for (int step = 0; step < kSteps; ++step) {
    double sum = 0.0;
    for (std::size_t i = 0; i < data.size(); ++i) {
      adam.zero_grad();
      const SubgoalLosses losses = subgoal_losses(model(data[i], goals[i]), data[i]);
      losses.total.backward();
      adam.step();
      sum += losses.total.item<double>();
    }
    if (step == 0)
      first = sum;
    last = sum;
  }
  RecordProperty("first_loss", std::to_string(first));
  RecordProperty("last_loss", std::to_string(last));
  std::printf("summed loss over 2 rollouts: %.3f -> %.3f\n", first, last);
  EXPECT_GT(first, 20.0);
  EXPECT_LT(last, 6.0);
}

// Forward and backward of one rollout of 8 subgoals at HLSM's sizes on one thread, with the
// CPU-sized language encoder on a 50-token goal (the figures in docs/subgoal_model.md).
TEST_F(SubgoalModelTest, ForwardBackwardTiming) {
  SubgoalModelConfig config;
  SubgoalModel model(config);
  BertEncoder encoder(BertConfig::cpu_small());
  const SubgoalModelInput in = synthetic_input(8);
  const torch::Tensor ids = torch::randint(1000, {1, 50}, torch::kLong);
  std::printf(
      "parameters: state %lld, language %lld, history %lld, predictor %lld, "
      "LingUNet %lld, total %lld; encoder %lld\n",
      static_cast<long long>(parameter_count(*model->state_encoder)),
      static_cast<long long>(parameter_count(*model->language_projection)),
      static_cast<long long>(parameter_count(*model->history)),
      static_cast<long long>(parameter_count(*model->predictor)),
      static_cast<long long>(parameter_count(*model->mask_refiner)),
      static_cast<long long>(parameter_count(*model)),
      static_cast<long long>(parameter_count(*encoder)));
  using Clock = std::chrono::steady_clock;
  constexpr int kRuns = 5;
  double model_ms = 0.0, total_ms = 0.0;
  for (int run = 0; run <= kRuns; ++run) {
    const auto t0 = Clock::now();
    subgoal_losses(model(in, torch::rand({1, config.language_width})), in).total.backward();
    const auto t1 = Clock::now();
    const torch::Tensor cls = encoder(ids).cls;
    subgoal_losses(model(in, cls), in).total.backward();
    const auto t2 = Clock::now();
    if (run == 0)
      continue;  // warm-up
    model_ms += std::chrono::duration<double, std::milli>(t1 - t0).count() / kRuns;
    total_ms += std::chrono::duration<double, std::milli>(t2 - t1).count() / kRuns;
  }
  std::printf("forward+backward, 8 subgoals, 1 thread: model %.1f ms, with encoder %.1f ms\n",
              model_ms, total_ms);
  EXPECT_GT(model_ms, 0.0);
}

// Two examples of one episode: Pickup of class 20 (one observed voxel, one unobserved), then
// Put on class 40 with no mask, holding class 20.
TEST_F(SubgoalModelTest, ConverterBuildsTheRolloutTensors) {
  constexpr int kApple = 20;
  VoxelMap map;
  std::vector<float> values(kNumClasses, 0.0f);
  values[kApple] = 0.8f;
  map.set_voxel(VoxelMap::index(10, 12, 3), values.data(), 1.0f, true);
  values[kApple] = 0.5f;
  map.set_voxel(VoxelMap::index(30, 30, 2), values.data(), 1.0f, false);
  std::vector<SubgoalExample> rollout(2);
  rollout[0].map = SparseVoxelMap::capture(map);
  rollout[0].type = SubgoalType::kPickup;
  rollout[0].argument_class = kApple;
  rollout[0].argument_voxels = {static_cast<std::uint16_t>(VoxelMap::index(10, 12, 3)),
                                static_cast<std::uint16_t>(VoxelMap::index(30, 30, 2))};
  rollout[1].map = rollout[0].map;
  rollout[1].inventory_class = kApple;
  rollout[1].history_types = {SubgoalType::kPickup};
  rollout[1].history_classes = {kApple};
  rollout[1].type = SubgoalType::kPut;
  rollout[1].argument_class = 40;
  const SubgoalModelInput in = make_subgoal_input(rollout);
  const auto pickup = static_cast<std::int64_t>(SubgoalType::kPickup);
  EXPECT_FLOAT_EQ(in.state[0][kApple].item<float>(), 0.8f);
  EXPECT_EQ(in.state[0].narrow(0, kNumClasses, kNumClasses).sum().item<float>(), 0.0f);
  EXPECT_EQ(in.state[1][kNumClasses + kApple].item<float>(), 1.0f);
  EXPECT_EQ(in.first_position, 0);
  EXPECT_TRUE(in.history_types.equal(torch::tensor({pickup}, torch::kLong)));
  EXPECT_TRUE(in.history_args.equal(torch::tensor({kApple + 1}, torch::kLong)));
  EXPECT_TRUE(in.args.equal(torch::tensor({kApple + 1, 41}, torch::kLong)));
  // The history tensor: nothing before the first, the Pickup's two cells at the second.
  EXPECT_EQ(in.history_tensor[0].sum().item<float>(), 0.0f);
  EXPECT_EQ(in.history_tensor[1][pickup].sum().item<float>(), 2.0f);
  EXPECT_EQ(in.history_tensor[1][pickup][30][30].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(in.argument_grid[0][10][12].item<float>(), 0.8f);
  EXPECT_FLOAT_EQ(in.argument_grid[0][30][30].item<float>(), 0.5f);
  // The target keeps the observed cell only; the Put has no mask.
  EXPECT_EQ(in.mask_target[0][10][12].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(in.mask_target[0].sum().item<float>(), 1.0f);
  EXPECT_TRUE(in.has_mask.equal(torch::tensor({true, false})));
  EXPECT_EQ(in.affordances[0][0][10][12].item<float>(), 1.0f);
  SubgoalModel model(test_config());
  const SubgoalLosses losses = subgoal_losses(model(in, torch::rand({1, kLanguageWidth})), in);
  EXPECT_TRUE(std::isfinite(losses.mask.item<double>()));
}

// Inference: a seeded proposal repeats, and its mask lies on the argument class's voxels.
TEST_F(SubgoalModelTest, ProposalIsSeededAndOnTheArgumentsVoxels) {
  VoxelMap map;
  std::vector<float> values(kNumClasses, 0.0f);
  for (int c = 0; c < kNumClasses; ++c) {
    values[c] = 1.0f;
    map.set_voxel(VoxelMap::index(c % kMapX, c / kMapX + 3, 2), values.data(), 1.0f, true);
    values[c] = 0.0f;
  }
  SubgoalExample example;
  example.map = SparseVoxelMap::capture(map);
  example.history_types = {SubgoalType::kOpen};
  example.history_classes = {7};
  const SubgoalModelInput in = make_subgoal_input({example});
  EXPECT_EQ(in.first_position, 1);
  SubgoalModel model(test_config());
  model->eval();
  const torch::Tensor cls = torch::rand({1, kLanguageWidth});
  std::mt19937 rng(3), again(3);
  int with_argument = 0;
  for (int i = 0; i < 5; ++i) {
    const SubgoalProposal p = propose_subgoal(model, in, cls, example.map, &rng);
    const SubgoalProposal q = propose_subgoal(model, in, cls, example.map, &again);
    EXPECT_EQ(p.type, q.type);
    ASSERT_EQ(p.argument_class, q.argument_class);
    if (p.argument_class < 0) {
      continue;
    }
    ++with_argument;
    const int c = p.argument_class;
    EXPECT_NEAR(p.mask.max().item<double>(), 1.0, 1e-6);
    EXPECT_EQ(p.mask[c % kMapX][c / kMapX + 3][2].item<float>(), 1.0f);
    EXPECT_EQ(p.mask.gt(0).sum().item<std::int64_t>(), 1);
  }
  EXPECT_GT(with_argument, 0);
}

}  // namespace
}  // namespace hlsm
