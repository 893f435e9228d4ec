#include "hlsm/core/random.h"

#include <stdexcept>

namespace hlsm {

std::uint64_t Rng::next() {
  state_ += 0x9e3779b97f4a7c15ULL;
  std::uint64_t z = state_;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

int Rng::uniform_int(int n) {
  if (n <= 0) {
    throw std::invalid_argument("Rng::uniform_int needs a positive bound");
  }
  return static_cast<int>(uniform() * n);
}

int Rng::categorical(const std::vector<float>& weights) {
  double total = 0.0;
  for (const float w : weights) {
    total += w > 0.0f ? w : 0.0f;
  }
  if (total <= 0.0) {
    return -1;
  }
  const double u = uniform() * total;
  double sum = 0.0;
  int last = -1;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] <= 0.0f) {
      continue;
    }
    sum += weights[i];
    last = static_cast<int>(i);
    if (u < sum) {
      return last;
    }
  }
  return last;  // rounding at the top end
}

Rng Rng::derive(std::uint64_t seed, std::uint64_t stream) {
  Rng mix(seed ^ (stream * 0xd1b54a32d192ed03ULL));
  return Rng(mix.next());
}

}  // namespace hlsm
