#pragma once
// Boxes and rays in AI2-THOR's world frame (y up, metres): the geometric vocabulary of the
// simulator's scenes, visibility and placement.

#include <array>
#include <cmath>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hlsm {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline constexpr double kDegToRad = M_PI / 180.0;

// An oriented box: centre, orientation (columns are the box's local axes in world
// coordinates) and half extents along those axes.
struct OrientedBox {
  Vec3 center = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
  Vec3 half_extents = Vec3::Zero();

  // The box from AI2-THOR's 8 objectOrientedBoundingBox corner points (any order).
  static OrientedBox from_corners(const std::array<Vec3, 8>& corners);
  static OrientedBox axis_aligned(const Vec3& center, const Vec3& half_extents);

  Vec3 to_local(const Vec3& world) const { return axes.transpose() * (world - center); }
  Vec3 to_world(const Vec3& local) const { return center + axes * local; }

  // Inside or on the box, with `margin` added to every half extent.
  bool contains(const Vec3& point, double margin = 0.0) const;
  // The closest point of the (solid) box to `point`.
  Vec3 closest_point(const Vec3& point) const;
  double distance(const Vec3& point) const { return (closest_point(point) - point).norm(); }

  // The world-aligned box that encloses this one: {min, max}.
  std::array<Vec3, 2> bounds() const;
  double min_y() const { return bounds()[0].y(); }
  double max_y() const { return bounds()[1].y(); }
  double volume() const { return 8.0 * half_extents.prod(); }
  // Its half extents along the axes of `frame` (columns): what it takes up in that frame.
  Vec3 extent_along(const Mat3& frame) const {
    return (frame.transpose() * axes).cwiseAbs() * half_extents;
  }
  // Its half extent along a unit `direction`.
  double half_extent_along(const Vec3& direction) const {
    return (axes.transpose() * direction).cwiseAbs().dot(half_extents);
  }
  // Standing upright: one of its axes (the second) along the world's vertical.
  bool upright() const { return std::fabs(axes(1, 1)) >= 0.99; }

  // The 8 corners, in a fixed order.
  std::array<Vec3, 8> corners() const;

  // Distance along the ray (origin + t * direction, direction of any length) at which it
  // enters the box, for t in [t_min, t_max]; nullopt if it misses. A ray starting
  // inside gives t_min.
  std::optional<double> intersect_ray(const Vec3& origin, const Vec3& direction, double t_min = 0.0,
                                      double t_max = 1e30) const;

  // The same box moved by `offset`.
  OrientedBox translated(const Vec3& offset) const;
};

// Whether the world-axis bounds of `a` and `b` overlap horizontally (in x and z): one
// stands over or under the other.
bool footprints_overlap(const OrientedBox& a, const OrientedBox& b);

// Rotation about the world y axis by `degrees`, AI2-THOR's yaw convention: 0 faces +z,
// 90 faces +x.
Mat3 yaw_rotation(double degrees);
// Unity's Euler rotation (degrees, applied z, then x, then y).
Mat3 euler_rotation(const Vec3& degrees);

}  // namespace hlsm
