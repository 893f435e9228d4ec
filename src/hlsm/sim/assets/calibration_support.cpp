#include "hlsm/sim/assets/calibration_support.h"

#include <algorithm>

namespace hlsm {

SceneCopies changed_copies(const std::map<std::string, const SceneAsset*>& assets,
                           const std::function<void(SceneAsset*)>& change) {
  SceneCopies out;
  for (const auto& [plan, asset] : assets) {
    SceneAsset& copy = out.copies[plan] = *asset;
    change(&copy);
    out.view[plan] = &copy;
  }
  return out;
}

namespace {

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

Vec3 median_point(const std::vector<Vec3>& points) {
  Vec3 m;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> values;
    values.reserve(points.size());
    for (const Vec3& p : points) {
      values.push_back(p[k]);
    }
    m[k] = median(values);
  }
  return m;
}

std::pair<int, double> best_quarter_turn(const std::function<double(int)>& score) {
  std::pair<int, double> best{0, score(0)};
  for (int q = 1; q < 4; ++q) {
    if (const double s = score(q); s > best.second) {
      best = {q, s};
    }
  }
  return best;
}

}  // namespace hlsm
