#include "hlsm/sim/assets/navigability.h"

#include <algorithm>
#include <cmath>

#include "hlsm/core/frames.h"

namespace hlsm {

namespace {

using Point = std::array<double, 2>;
using Polygon = std::vector<Point>;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// The convex hull of the box's corners seen from above, counter-clockwise.
Polygon footprint(const OrientedBox& box) {
  Polygon points;
  for (const Vec3& c : box.corners()) {
    points.push_back({c.x(), c.z()});
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() <= 2) {
    return points;
  }
  Polygon hull(2 * points.size());
  std::size_t k = 0;
  for (const Point& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) {
      --k;
    }
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0.0) {
      --k;
    }
    hull[k++] = points[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double segment_distance(const Point& p, const Point& a, const Point& b) {
  const double dx = b[0] - a[0];
  const double dz = b[1] - a[1];
  const double length = dx * dx + dz * dz;
  const double t =
      length > 0.0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dz) / length, 0.0, 1.0) : 0.0;
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dz);
}

// Horizontal distance from `p` to the polygon (0 inside it).
double distance(const Point& p, const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n == 1) {
    return std::hypot(p[0] - polygon[0][0], p[1] - polygon[0][1]);
  }
  bool inside = n > 2;
  for (std::size_t i = 0; i < n && inside; ++i) {
    inside = cross(polygon[i], polygon[(i + 1) % n], p) >= 0.0;
  }
  if (inside) {
    return 0.0;
  }
  double best = 1e30;
  for (std::size_t i = 0; i < (n > 2 ? n : 1); ++i) {
    best = std::min(best, segment_distance(p, polygon[i], polygon[(i + 1) % n]));
  }
  return best;
}

Point centre(const std::array<int, 2>& cell) {
  return {cell[0] * kGridCell, cell[1] * kGridCell};
}

bool is_obstacle_type(const MetadataObject& m) {
  return m.object_type != "Floor" && m.object_type != "Window" &&
         m.object_type != "ShowerCurtain" && !m.flags.pickupable;
}

std::vector<Polygon> obstacles(const std::vector<MetadataObject>& metadata, double floor_y,
                               const std::set<std::array<int, 2>>& layout) {
  std::vector<Polygon> out;
  for (const MetadataObject& m : metadata) {
    if (!is_obstacle_type(m) || m.box.max_y() <= floor_y + kBodyBottom ||
        m.box.min_y() >= floor_y + kBodyTop) {
      continue;
    }
    Polygon shape = footprint(m.box);
    const bool covers_layout = std::any_of(layout.begin(), layout.end(), [&](const auto& cell) {
      return distance(centre(cell), shape) < 1e-3;
    });
    if (!covers_layout) {
      out.push_back(std::move(shape));
    }
  }
  return out;
}

}  // namespace

std::set<std::array<int, 2>> geometric_cells(const std::vector<MetadataObject>& metadata,
                                             const std::set<std::array<int, 2>>& layout) {
  std::set<std::array<int, 2>> added;
  bool has_floor = false;
  Vec3 floor_min = Vec3::Constant(1e30);
  Vec3 floor_max = Vec3::Constant(-1e30);
  for (const MetadataObject& m : metadata) {
    if (m.object_type == "Floor") {
      has_floor = true;
      const auto b = m.box.bounds();
      floor_min = floor_min.cwiseMin(b[0]);
      floor_max = floor_max.cwiseMax(b[1]);
    }
  }
  if (!has_floor) {
    return added;
  }
  const std::vector<Polygon> blocking = obstacles(metadata, floor_max.y(), layout);
  constexpr std::array<std::array<int, 2>, 8> kNeighbours = {
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};
  for (const auto& cell : layout) {
    for (const auto& side : kNeighbours) {
      const std::array<int, 2> c = {cell[0] + side[0], cell[1] + side[1]};
      if (layout.count(c) > 0 || added.count(c) > 0) {
        continue;
      }
      const Point p = centre(c);
      const double margin = std::min(
          {p[0] - floor_min.x(), floor_max.x() - p[0], p[1] - floor_min.z(), floor_max.z() - p[1]});
      const bool clear = std::all_of(blocking.begin(), blocking.end(), [&](const Polygon& o) {
        return distance(p, o) >= kAgentClearance;
      });
      if (margin >= kFloorMargin && clear) {
        added.insert(c);
      }
    }
  }
  return added;
}

}  // namespace hlsm
