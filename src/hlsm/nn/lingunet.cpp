#include "hlsm/nn/lingunet.h"

#include <vector>

namespace hlsm {

namespace {

constexpr int kLevels = 3;
constexpr double kLeakySlope = 0.01;

torch::nn::Conv2d conv3x3(std::int64_t in, std::int64_t out, std::int64_t stride) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3).stride(stride).padding(1));
}

torch::nn::InstanceNorm2d instance_norm(std::int64_t channels) {
  return torch::nn::InstanceNorm2d(torch::nn::InstanceNorm2dOptions(channels).affine(true));
}

torch::Tensor leaky(const torch::Tensor& x) {
  return torch::leaky_relu(x, kLeakySlope);
}

}  // namespace

DoubleConvImpl::DoubleConvImpl(std::int64_t in, std::int64_t out, std::int64_t stride)
    : conv1(register_module("conv1", conv3x3(in, out, stride))),
      conv2(register_module("conv2", conv3x3(out, out, 1))),
      norm1(register_module("norm1", instance_norm(out))),
      norm2(register_module("norm2", instance_norm(out))) {}

torch::Tensor DoubleConvImpl::forward(const torch::Tensor& x) {
  return leaky(norm2(conv2(leaky(norm1(conv1(x))))));
}

LingUNetImpl::LingUNetImpl(const LingUNetConfig& config) : config_(config) {
  input_dropout = register_module("input_dropout", torch::nn::Dropout(config.dropout));
  deep_dropout = register_module("deep_dropout", torch::nn::Dropout(config.dropout));
  encoders = register_module("encoders", torch::nn::ModuleList());
  filters = register_module("filters", torch::nn::ModuleList());
  decoders = register_module("decoders", torch::nn::ModuleList());
  decoder_norms = register_module("decoder_norms", torch::nn::ModuleList());
  const std::int64_t h = config.hidden;
  const std::int64_t b = config.bottleneck;
  for (int level = 0; level < kLevels; ++level) {
    encoders->push_back(DoubleConv(level == 0 ? config.in_channels : h, h, 2));
    filters->push_back(torch::nn::Linear(config.context, h * b));
  }
  // Deepest first: the deepest reads its filtered level only, the others also the level
  // below's output; the last gives the output channels at the input's size.
  for (int level = kLevels - 1; level >= 0; --level) {
    const std::int64_t in = level == kLevels - 1 ? b : h + b;
    const std::int64_t out = level == 0 ? config.out_channels : h;
    decoders->push_back(torch::nn::ConvTranspose2d(
        torch::nn::ConvTranspose2dOptions(in, out, 3).stride(2).padding(1)));
    if (level > 0) {
      decoder_norms->push_back(instance_norm(out));
    }
  }
}

torch::Tensor LingUNetImpl::forward(const torch::Tensor& x, const torch::Tensor& context) {
  TORCH_CHECK(x.dim() == 4 && x.size(1) == config_.in_channels, "LingUNet: bad input shape");
  const std::int64_t h = config_.hidden;
  const std::int64_t b = config_.bottleneck;
  const torch::Tensor language = torch::nn::functional::normalize(
      context, torch::nn::functional::NormalizeFuncOptions().dim(1));
  std::vector<torch::Tensor> levels;  // each level's input size and its filtered output
  std::vector<std::vector<std::int64_t>> sizes;
  torch::Tensor y = input_dropout(x);
  for (int level = 0; level < kLevels; ++level) {
    sizes.push_back({y.size(2), y.size(3)});
    y = encoders[level]->as<DoubleConv>()->forward(y);
    if (level == kLevels - 1) {
      y = deep_dropout(y);
    }
    // Per example, a unit-norm [bottleneck, hidden] 1x1 filter from the language vector.
    torch::Tensor f = filters[level]->as<torch::nn::Linear>()->forward(language);
    f = torch::nn::functional::normalize(f, torch::nn::functional::NormalizeFuncOptions().dim(1));
    f = f.view({-1, b, h}).expand({y.size(0), b, h});
    levels.push_back(torch::einsum("bchw,boc->bohw", {y, f}));
  }
  torch::Tensor up;
  for (int i = 0; i < kLevels; ++i) {
    const int level = kLevels - 1 - i;
    const torch::Tensor in = i == 0 ? levels[level] : torch::cat({up, levels[level]}, 1);
    const std::vector<std::int64_t>& size = sizes[level];
    up = decoders[i]->as<torch::nn::ConvTranspose2d>()->forward(in, size);
    if (level > 0) {
      up = leaky(decoder_norms[i]->as<torch::nn::InstanceNorm2d>()->forward(up));
    }
  }
  return up;
}

torch::Tensor spatial_log_softmax(const torch::Tensor& logits) {
  return torch::log_softmax(logits.flatten(1), 1).view_as(logits);
}

}  // namespace hlsm
