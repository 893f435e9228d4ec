#pragma once
// Seeded randomness for every random choice of the agent (docs/architecture.md): a small
// generator (splitmix64) with its own uniform and categorical draws, so the same seed gives
// the same episode on every platform (std:: distributions differ between libraries).

#include <cstdint>
#include <vector>

namespace hlsm {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : state_(seed) {}

  std::uint64_t next();
  // Uniform in [0, 1).
  double uniform();
  // Uniform in [0, n); n must be positive.
  int uniform_int(int n);
  // An index drawn with probability proportional to `weights` (non-negative); -1 if they
  // sum to zero.
  int categorical(const std::vector<float>& weights);
  // A generator for a sub-task (an episode of a run), independent of this one's stream.
  static Rng derive(std::uint64_t seed, std::uint64_t stream);

 private:
  std::uint64_t state_;
};

}  // namespace hlsm
