#pragma once
// HLSM's depth confidence mask: depth is a distribution over 50 bins of 0.1 m; a pixel's
// MLE depth is trusted when the spread between the 5th and 95th percentiles is below 0.3 x
// the expected depth, or below 1.0 x it where the current subgoal's argument class is
// segmented (> 0.5). Untrusted pixels are not projected.

#include <array>

namespace hlsm {

inline constexpr int kDepthBins = 50;
inline constexpr float kDepthBinSize = 0.1f;

// The largest bin whose cumulative probability is below p (-1 if the first bin is not).
int depth_percentile(const float* bins, float p);
// Argmax bin x 0.1 m, no half-bin offset (as the original).
float depth_mle(const float* bins);
// E[d] = sum over bins of p_k * k * 0.1 m.
float depth_expectation(const float* bins);

// Whether a pixel's depth is trusted; `argument_probability` is the segmentation of the
// subgoal's argument class at the pixel (0 without a subgoal).
bool depth_trusted(const float* bins, float argument_probability);

// The training target bin of a metric depth: floor(clamp(d / 5, 0, 0.999) * 50).
int depth_bin(float depth);

}  // namespace hlsm
