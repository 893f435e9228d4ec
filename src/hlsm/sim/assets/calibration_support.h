#pragma once
// What the calibrations against ALFRED's recorded bboxes share: copies of the scenes to try
// a variant of them on, medians, the best of four quarter turns, and the thresholds a fit
// must pass.

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "hlsm/core/geometry.h"
#include "hlsm/sim/scene/scene_asset.h"

namespace hlsm {

// A fit needs this many samples, and must beat what it replaces by this margin (of mean
// bbox IoU, or of the share of samples it gets right), to be kept.
inline constexpr int kMinCalibrationSamples = 8;
inline constexpr double kMinIouGain = 0.05;

// Copies of the scenes, each changed by `change`, and a view of them by floor plan (the
// fits try each variant of the shapes on every scene).
struct SceneCopies {
  std::map<std::string, SceneAsset> copies;
  std::map<std::string, const SceneAsset*> view;
};
SceneCopies changed_copies(const std::map<std::string, const SceneAsset*>& assets,
                           const std::function<void(SceneAsset*)>& change);

// The median of each coordinate.
Vec3 median_point(const std::vector<Vec3>& points);

// The quarter turn (0 to 3) that scores highest, and its score; the lowest turn on ties.
std::pair<int, double> best_quarter_turn(const std::function<double(int)>& score);

}  // namespace hlsm
