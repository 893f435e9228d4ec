#include "hlsm/core/geometry.h"

#include <algorithm>
#include <cmath>

namespace hlsm {

OrientedBox OrientedBox::axis_aligned(const Vec3& center, const Vec3& half_extents) {
  OrientedBox box;
  box.center = center;
  box.half_extents = half_extents.cwiseAbs();
  return box;
}

OrientedBox OrientedBox::from_corners(const std::array<Vec3, 8>& corners) {
  // The centre is the mean; the edges from the corner nearest the first give the axes.
  OrientedBox box;
  Vec3 sum = Vec3::Zero();
  for (const Vec3& c : corners) {
    sum += c;
  }
  box.center = sum / 8.0;
  // The box's edges at corner 0 are the shortest difference vectors to other corners that
  // are mutually orthogonal (a face diagonal can be shorter than the longest edge).
  std::array<std::pair<double, Vec3>, 7> edges;
  for (int i = 1; i < 8; ++i) {
    const Vec3 e = corners[i] - corners[0];
    edges[i - 1] = {e.squaredNorm(), e};
  }
  std::sort(edges.begin(), edges.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  Vec3 axis[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  double length[3] = {0.0, 0.0, 0.0};
  int found = 0;
  for (const auto& [squared, e] : edges) {
    if (found == 3) {
      break;
    }
    const double l = std::sqrt(squared);
    if (l < 1e-9) {
      continue;
    }
    const Vec3 u = e / l;
    bool orthogonal = true;
    for (int k = 0; k < found; ++k) {
      orthogonal = orthogonal && std::fabs(u.dot(axis[k])) < 0.2;
    }
    if (orthogonal) {
      axis[found] = u;
      length[found] = l;
      ++found;
    }
  }
  // Degenerate boxes (flat objects) fall back to completing the frame.
  for (int k = 0; k < 3; ++k) {
    if (axis[k].isZero()) {
      const Vec3& a = axis[(k + 1) % 3];
      const Vec3& b = axis[(k + 2) % 3];
      axis[k] = a.cross(b).normalized();
      if (!axis[k].allFinite() || axis[k].isZero()) {
        axis[k] = Vec3::Unit(k);
      }
    }
  }
  // Order the axes so the one closest to world y is the local y (keeps yaw meaningful).
  int up = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::fabs(axis[k].y()) > std::fabs(axis[up].y())) {
      up = k;
    }
  }
  const int x = (up + 1) % 3;
  const int z = (up + 2) % 3;
  const Vec3 ay = axis[up].y() < 0 ? Vec3(-axis[up]) : axis[up];
  // Re-orthonormalise against small numerical skew in the metadata; right-handed.
  const Vec3 ax = (axis[x] - axis[x].dot(ay) * ay).normalized();
  box.axes.col(0) = ax;
  box.axes.col(1) = ay;
  box.axes.col(2) = ax.cross(ay);
  box.half_extents = Vec3(length[x], length[up], length[z]) / 2.0;
  return box;
}

bool OrientedBox::contains(const Vec3& point, double margin) const {
  const Vec3 local = to_local(point);
  return (local.cwiseAbs().array() <= (half_extents.array() + margin)).all();
}

Vec3 OrientedBox::closest_point(const Vec3& point) const {
  const Vec3 local = to_local(point).cwiseMax(-half_extents).cwiseMin(half_extents);
  return to_world(local);
}

std::array<Vec3, 2> OrientedBox::bounds() const {
  const Vec3 extent = axes.cwiseAbs() * half_extents;
  return {center - extent, center + extent};
}

bool footprints_overlap(const OrientedBox& a, const OrientedBox& b) {
  const auto p = a.bounds();
  const auto q = b.bounds();
  return p[0].x() < q[1].x() && p[1].x() > q[0].x() && p[0].z() < q[1].z() && p[1].z() > q[0].z();
}

std::array<Vec3, 8> OrientedBox::corners() const {
  std::array<Vec3, 8> out;
  for (int i = 0; i < 8; ++i) {
    const Vec3 sign((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    out[i] = to_world(sign.cwiseProduct(half_extents));
  }
  return out;
}

std::optional<double> OrientedBox::intersect_ray(const Vec3& origin, const Vec3& direction,
                                                 double t_min, double t_max) const {
  // Slab test in the box's frame.
  const Vec3 o = to_local(origin);
  const Vec3 d = axes.transpose() * direction;
  double lo = t_min;
  double hi = t_max;
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(d[k]) < 1e-12) {
      if (std::fabs(o[k]) > half_extents[k]) {
        return std::nullopt;
      }
      continue;
    }
    double t0 = (-half_extents[k] - o[k]) / d[k];
    double t1 = (half_extents[k] - o[k]) / d[k];
    if (t0 > t1) {
      std::swap(t0, t1);
    }
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) {
      return std::nullopt;
    }
  }
  return lo;
}

OrientedBox OrientedBox::translated(const Vec3& offset) const {
  OrientedBox box = *this;
  box.center += offset;
  return box;
}

Mat3 yaw_rotation(double degrees) {
  // Unity's rotation about +y is clockwise seen from above: +z turns towards +x.
  return Eigen::AngleAxisd(degrees * kDegToRad, Vec3::UnitY()).toRotationMatrix();
}

Mat3 euler_rotation(const Vec3& degrees) {
  const Mat3 rx = Eigen::AngleAxisd(degrees.x() * kDegToRad, Vec3::UnitX()).toRotationMatrix();
  const Mat3 ry = Eigen::AngleAxisd(degrees.y() * kDegToRad, Vec3::UnitY()).toRotationMatrix();
  const Mat3 rz = Eigen::AngleAxisd(degrees.z() * kDegToRad, Vec3::UnitZ()).toRotationMatrix();
  return ry * rx * rz;
}

}  // namespace hlsm
