#pragma once
// LingUNet (Misra et al. 2018), as HLSM's argument-mask refiner uses it (reference §3,
// `unets/lingunet_3.py`): a 3-level U-Net over the 61x61 floor plan whose skip connections
// pass through 1x1 filters computed from a language vector.

#include <cstdint>

#include <torch/torch.h>

namespace hlsm {

struct LingUNetConfig {
  std::int64_t in_channels = 25;  // 9 history + 9 proposal + 7 affordances
  std::int64_t out_channels = 1;
  std::int64_t hidden = 32;      // every encoder level's channels
  std::int64_t bottleneck = 16;  // the language filters' output channels
  std::int64_t context = 128;    // the language vector's width
  double dropout = 0.5;          // on the input and the deepest level
};

// Two 3x3 convolutions (the first with `stride`), each with InstanceNorm and LeakyReLU.
class DoubleConvImpl : public torch::nn::Module {
 public:
  DoubleConvImpl(std::int64_t in, std::int64_t out, std::int64_t stride);
  torch::Tensor forward(const torch::Tensor& x);

  torch::nn::Conv2d conv1{nullptr};
  torch::nn::Conv2d conv2{nullptr};
  torch::nn::InstanceNorm2d norm1{nullptr};
  torch::nn::InstanceNorm2d norm2{nullptr};
};
TORCH_MODULE(DoubleConv);

class LingUNetImpl : public torch::nn::Module {
 public:
  explicit LingUNetImpl(const LingUNetConfig& config = {});
  // x: [B, in_channels, H, W]; context: [B, context] (or [1, context], shared). Returns the
  // logits [B, out_channels, H, W] at the input's size (61 -> 31 -> 16 -> 8 and back).
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& context);

  const LingUNetConfig& config() const { return config_; }

  torch::nn::Dropout input_dropout{nullptr};
  torch::nn::Dropout deep_dropout{nullptr};
  torch::nn::ModuleList encoders{nullptr};  // DoubleConv per level
  torch::nn::ModuleList filters{nullptr};   // Linear(context -> hidden * bottleneck) per level
  torch::nn::ModuleList decoders{nullptr};  // ConvTranspose2d per level, deepest first
  torch::nn::ModuleList decoder_norms{nullptr};

 private:
  LingUNetConfig config_;
};
TORCH_MODULE(LingUNet);

// Log-softmax over each map's whole grid: logits [B, H, W] -> log-probabilities [B, H, W].
torch::Tensor spatial_log_softmax(const torch::Tensor& logits);

}  // namespace hlsm
