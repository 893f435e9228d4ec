#pragma once
// Named LibTorch parameters to and from safetensors files (docs/checkpoints.md): the
// weights, optionally Adam's moments ("optimizer.exp_avg.<name>", "optimizer.exp_avg_sq.<name>")
// and integer metadata. Every tensor is shape-checked before the first is copied, so a
// mismatched file is refused whole, with an error naming the file and the tensor.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include "hlsm/core/safetensors.h"

namespace hlsm {

using NamedTensors = std::vector<std::pair<std::string, torch::Tensor>>;

// A module's parameters, each named `prefix` + its module path.
NamedTensors prefixed_parameters(torch::nn::Module& module, const std::string& prefix);

// The step Adam has counted (0 before its first step).
std::int64_t adam_step(const torch::optim::Optimizer& optimizer, const NamedTensors& parameters);

// Writes `parameters` (and, with an optimizer, its Adam moments, and "adam_step" in the
// metadata) to `path` atomically.
void save_parameters(const std::filesystem::path& path, const NamedTensors& parameters,
                     std::map<std::string, std::string> metadata,
                     const torch::optim::Optimizer* optimizer = nullptr);

// Throws DataError naming the file and the tensor unless `file` holds every parameter with
// its shape.
void check_parameters(const SafeTensorsFile& file, const NamedTensors& parameters);

// Copies `file`'s tensors into `parameters` (and, with an optimizer and a non-zero
// "adam_step", Adam's moments into it). Throws DataError naming the file and the tensor
// when one is missing or of another shape; nothing is copied before everything is checked.
void load_parameters(const SafeTensorsFile& file, const NamedTensors& parameters,
                     torch::optim::Optimizer* optimizer = nullptr);

// The metadata integer `key`; throws DataError naming the field when absent or not one.
std::int64_t metadata_int(const SafeTensorsFile& file, const std::string& key);
// Throws DataError naming the field unless it holds `want`.
void expect_metadata(const SafeTensorsFile& file, const std::string& key, std::int64_t want);

}  // namespace hlsm
