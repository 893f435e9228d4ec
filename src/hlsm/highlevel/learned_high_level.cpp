#include "hlsm/highlevel/learned_high_level.h"

#include <algorithm>
#include <random>

#include "hlsm/nn/subgoal_model_file.h"

namespace hlsm {
namespace {

// The held object's class, or -1 (the inventory is a one-hot of it).
int inventory_class(const Inventory* inventory) {
  if (inventory == nullptr || inventory->empty()) {
    return -1;
  }
  const auto& c = inventory->classes;
  return static_cast<int>(std::max_element(c.begin(), c.end()) - c.begin());
}

std::vector<float> to_vector(const torch::Tensor& t) {
  const torch::Tensor flat = t.contiguous().view(-1);
  return std::vector<float>(flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel());
}

}  // namespace

LearnedHighLevel::LearnedHighLevel(SubgoalModelBundle* bundle, const std::string& instruction,
                                   const SubgoalAblation& ablation)
    : bundle_(bundle), ablation_(ablation) {
  torch::NoGradGuard no_grad;
  const WordPieceTokenizer tokenizer(bundle->vocabulary);
  const auto [ids, mask] =
      encode_goal(tokenizer, ablation.language ? std::string() : instruction, kDefaultMaxLength);
  language_ = bundle->model->language_vector(bundle->encoder->forward(ids, mask).cls);
  history_tensor_ = torch::zeros({1, kNumSubgoalTypes, kMapX, kMapY});
}

Subgoal LearnedHighLevel::next(const HighLevelInput& input, Rng& rng) {
  torch::NoGradGuard no_grad;
  SubgoalExample e;
  e.map = SparseVoxelMap::capture(*input.map);
  e.inventory_class = inventory_class(input.inventory);
  if (!ablation_.history) {
    for (const auto& [type, cls] : passed_) {
      e.history_types.push_back(type);
      e.history_classes.push_back(cls);
    }
  }
  SubgoalModelInput in = make_subgoal_input({e});
  history_tensor_ = torch::zeros({1, kNumSubgoalTypes, kMapX, kMapY});
  if (!ablation_.history && input.history != nullptr) {
    const std::vector<float>& h = input.history->tensor();
    std::copy(h.begin(), h.end(), history_tensor_.data_ptr<float>());
  }
  in.history_tensor = history_tensor_;
  if (ablation_.state) {
    in.state.zero_();
  }
  SubgoalModel& model = bundle_->model;
  auto [type_logp, arg_logp] = model->predictor(model->context(in, language_));
  std::mt19937 gen(static_cast<std::mt19937::result_type>(rng.next()));
  Subgoal subgoal;
  const int type = sample_subgoal_type(type_logp[0].exp(), &gen);
  subgoal.type = static_cast<SubgoalType>(type);
  if (subgoal.type == SubgoalType::kStop) {
    return subgoal;
  }
  subgoal.argument_class = sample_subgoal_argument(arg_logp[0][type].exp(), &gen) - 1;
  subgoal.argument_mask = argument_mask(subgoal, *input.map);
  return subgoal;
}

std::vector<float> LearnedHighLevel::argument_mask(const Subgoal& subgoal,
                                                   const VoxelMap& map) const {
  if (subgoal.argument_class < 0) {
    return {};
  }
  torch::NoGradGuard no_grad;
  const torch::Tensor volume =
      argument_volume(SparseVoxelMap::capture(map), subgoal.argument_class);
  if (volume.max().item<float>() <= 0.0f) {
    return {};  // the class is not in the map yet: the low level explores
  }
  const std::vector<float> affordances = map.affordances();
  const torch::Tensor aff = torch::from_blob(const_cast<float*>(affordances.data()),
                                             {1, kNumAffordances, kMapX, kMapY}, torch::kFloat);
  const torch::Tensor mask_logp = bundle_->model->refine_mask(
      history_tensor_, torch::tensor({static_cast<std::int64_t>(subgoal.type)}, torch::kLong),
      volume.amax(2).unsqueeze(0), aff, language_);
  return to_vector(lift_mask(volume, mask_logp[0]));
}

void LearnedHighLevel::finished(const Subgoal& subgoal, bool passed) {
  if (passed) {
    passed_.emplace_back(subgoal.type, subgoal.argument_class);
  }
}

}  // namespace hlsm
