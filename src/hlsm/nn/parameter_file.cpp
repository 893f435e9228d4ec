#include "hlsm/nn/parameter_file.h"

#include "hlsm/core/error.h"

namespace hlsm {
namespace {

std::vector<float> to_floats(const torch::Tensor& tensor) {
  const torch::Tensor flat = tensor.detach().to(torch::kFloat).contiguous().view(-1);
  return std::vector<float>(flat.data_ptr<float>(), flat.data_ptr<float>() + flat.numel());
}

std::vector<std::int64_t> shape_of(const torch::Tensor& tensor) {
  return std::vector<std::int64_t>(tensor.sizes().begin(), tensor.sizes().end());
}

// The tensor `name` of `file` as a torch tensor of `like`'s shape (checked first).
torch::Tensor read_like(const SafeTensorsFile& file, const std::string& name,
                        const torch::Tensor& like) {
  const SafeTensor& tensor = file.at(name);
  expect_shape(tensor, shape_of(like), file.file());
  std::vector<float> values = tensor_floats(tensor, file.file());
  return torch::from_blob(values.data(), like.sizes(), torch::kFloat).clone();
}

// Adam's state key of a parameter (as torch::optim::Adam looks it up).
std::string state_key(const torch::Tensor& param) {
  return c10::guts::to_string(param.unsafeGetTensorImpl());
}

const torch::optim::AdamParamState* adam_state(const torch::optim::Optimizer& optimizer,
                                               const torch::Tensor& param) {
  const auto& state = optimizer.state();
  const auto it = state.find(state_key(param));
  return it == state.end() ? nullptr
                           : &static_cast<const torch::optim::AdamParamState&>(*it->second);
}

}  // namespace

NamedTensors prefixed_parameters(torch::nn::Module& module, const std::string& prefix) {
  NamedTensors out;
  for (auto& item : module.named_parameters()) {
    out.emplace_back(prefix + item.key(), item.value());
  }
  return out;
}

std::int64_t adam_step(const torch::optim::Optimizer& optimizer, const NamedTensors& parameters) {
  const auto* state = parameters.empty() ? nullptr : adam_state(optimizer, parameters[0].second);
  return state != nullptr ? state->step() : 0;
}

void save_parameters(const std::filesystem::path& path, const NamedTensors& parameters,
                     std::map<std::string, std::string> metadata,
                     const torch::optim::Optimizer* optimizer) {
  std::vector<std::pair<std::string, std::vector<float>>> buffers;
  std::vector<std::vector<std::int64_t>> shapes;
  for (const auto& [name, param] : parameters) {
    buffers.emplace_back(name, to_floats(param));
    shapes.push_back(shape_of(param));
    const auto* adam = optimizer != nullptr ? adam_state(*optimizer, param) : nullptr;
    if (adam != nullptr) {
      buffers.emplace_back("optimizer.exp_avg." + name, to_floats(adam->exp_avg()));
      shapes.push_back(shape_of(param));
      buffers.emplace_back("optimizer.exp_avg_sq." + name, to_floats(adam->exp_avg_sq()));
      shapes.push_back(shape_of(param));
    }
  }
  if (optimizer != nullptr) {
    metadata["adam_step"] = std::to_string(adam_step(*optimizer, parameters));
  }
  std::vector<SafeTensor> tensors;
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    tensors.push_back(tensor_view(buffers[i].first, shapes[i], buffers[i].second));
  }
  write_safetensors(path, tensors, metadata);
}

void check_parameters(const SafeTensorsFile& file, const NamedTensors& parameters) {
  for (const auto& [name, param] : parameters) {
    expect_shape(file.at(name), shape_of(param), file.file());
  }
}

void load_parameters(const SafeTensorsFile& file, const NamedTensors& parameters,
                     torch::optim::Optimizer* optimizer) {
  std::vector<torch::Tensor> weights;
  for (const auto& [name, param] : parameters) {
    weights.push_back(read_like(file, name, param));
  }
  const std::int64_t step = optimizer != nullptr ? metadata_int(file, "adam_step") : 0;
  std::vector<std::pair<torch::Tensor, torch::Tensor>> moments;
  if (step > 0) {
    for (const auto& [name, param] : parameters) {
      moments.emplace_back(read_like(file, "optimizer.exp_avg." + name, param),
                           read_like(file, "optimizer.exp_avg_sq." + name, param));
    }
  }
  torch::NoGradGuard no_grad;
  if (optimizer != nullptr) {
    optimizer->state().clear();
  }
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const torch::Tensor& param = parameters[i].second;
    param.copy_(weights[i]);
    if (step > 0) {
      auto adam = std::make_unique<torch::optim::AdamParamState>();
      adam->step(step);
      adam->exp_avg(moments[i].first);
      adam->exp_avg_sq(moments[i].second);
      optimizer->state()[state_key(param)] = std::move(adam);
    }
  }
}

std::int64_t metadata_int(const SafeTensorsFile& file, const std::string& key) {
  const auto it = file.metadata().find(key);
  if (it == file.metadata().end()) {
    throw DataError(file.file(), "__metadata__." + key, "missing");
  }
  try {
    std::size_t used = 0;
    const long long value = std::stoll(it->second, &used);
    if (used == it->second.size()) {
      return value;
    }
  } catch (const std::exception&) {
  }
  throw DataError(file.file(), "__metadata__." + key, "'" + it->second + "' is not an integer");
}

void expect_metadata(const SafeTensorsFile& file, const std::string& key, std::int64_t want) {
  const std::int64_t got = metadata_int(file, key);
  if (got != want) {
    throw DataError(file.file(), "__metadata__." + key,
                    "is " + std::to_string(got) + ", but this run's is " + std::to_string(want));
  }
}

}  // namespace hlsm
