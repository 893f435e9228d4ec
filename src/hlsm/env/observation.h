#pragma once
// What an environment returns after reset and after each step.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hlsm {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> data;  // row-major, interleaved channels
};

struct Observation {
  Image rgb;  // 300x300x3
  bool last_action_success = true;
  std::string error;  // the reason a failed action failed
  // Privileged inputs of HLSM's own ablations, filled only when the switch asks for them.
  std::optional<std::vector<float>> depth;                // metres, 300x300
  std::optional<std::vector<std::int32_t>> instance;      // instance ids, 300x300
  std::optional<std::vector<std::int16_t>> segmentation;  // class index per pixel, 300x300
};

}  // namespace hlsm
