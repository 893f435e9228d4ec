#include "hlsm/training/subgoal_evaluation.h"

namespace hlsm {

std::vector<SubgoalModelInput> ablated_inputs(const std::vector<SubgoalExample>& rollout,
                                              const SubgoalAblation& ablation) {
  std::vector<SubgoalModelInput> inputs;
  if (ablation.history) {
    for (SubgoalExample e : rollout) {
      e.history_types.clear();
      e.history_classes.clear();
      inputs.push_back(make_subgoal_input({e}));
    }
  } else {
    inputs.push_back(make_subgoal_input(rollout));
  }
  if (ablation.state) {
    for (SubgoalModelInput& in : inputs) {
      in.state.zero_();
    }
  }
  return inputs;
}

SubgoalMetrics evaluate_subgoal_model(SubgoalModelBundle& bundle,
                                      const std::vector<SubgoalRollout>& rollouts,
                                      const SubgoalAblation& ablation,
                                      const EvaluationProgress& progress) {
  torch::NoGradGuard no_grad;
  bundle.eval();
  const WordPieceTokenizer tokenizer(bundle.vocabulary);
  SubgoalMetrics m;
  std::size_t type_right = 0, arg_right = 0, joint_right = 0, plans_right = 0;
  double mass = 0.0;
  std::size_t total = 0;
  for (const SubgoalRollout& r : rollouts) {
    total += r.goals.size();
  }
  for (const SubgoalRollout& rollout : rollouts) {
    const std::vector<SubgoalModelInput> inputs = ablated_inputs(rollout.examples, ablation);
    for (const std::string& goal : rollout.goals) {
      const auto [ids, mask] =
          encode_goal(tokenizer, ablation.language ? std::string() : goal, kDefaultMaxLength);
      const torch::Tensor cls = bundle.encoder->forward(ids, mask).cls;
      bool plan_right = true;
      for (const SubgoalModelInput& in : inputs) {
        const SubgoalModelOutput out = bundle.model->forward(in, cls);
        const torch::Tensor types = out.type_logp.argmax(1);
        const torch::Tensor rows = torch::arange(in.types.size(0));
        const torch::Tensor args = out.arg_logp.index({rows, in.types}).argmax(1);
        const torch::Tensor masses = (out.mask_logp.exp() * (in.mask_target > 0)).sum({1, 2});
        for (std::int64_t k = 0; k < in.types.size(0); ++k) {
          const std::int64_t type = in.types[k].item<std::int64_t>();
          const bool type_ok = types[k].item<std::int64_t>() == type;
          const bool needs_arg = type != static_cast<std::int64_t>(SubgoalType::kStop);
          const bool arg_ok = args[k].item<std::int64_t>() == in.args[k].item<std::int64_t>();
          type_right += type_ok ? 1 : 0;
          if (needs_arg) {
            ++m.with_argument;
            arg_right += arg_ok ? 1 : 0;
          }
          const bool joint = type_ok && (!needs_arg || arg_ok);
          joint_right += joint ? 1 : 0;
          plan_right = plan_right && joint;
          if (in.has_mask[k].item<bool>()) {
            ++m.with_mask;
            mass += masses[k].item<double>();
          }
          ++m.subgoals;
        }
      }
      plans_right += plan_right ? 1 : 0;
      ++m.episodes;
      if (progress) {
        progress(m.episodes, total);
      }
    }
  }
  auto ratio = [](double a, std::size_t b) { return b > 0 ? a / static_cast<double>(b) : 0.0; };
  m.type_accuracy = ratio(static_cast<double>(type_right), m.subgoals);
  m.arg_accuracy = ratio(static_cast<double>(arg_right), m.with_argument);
  m.joint_accuracy = ratio(static_cast<double>(joint_right), m.subgoals);
  m.plan_exact_match = ratio(static_cast<double>(plans_right), m.episodes);
  m.mask_target_mass = ratio(mass, m.with_mask);
  return m;
}

}  // namespace hlsm
