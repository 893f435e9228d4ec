#include "hlsm/sim/assets/bbox_geometry.h"

#include <algorithm>
#include <cmath>

namespace hlsm {

double focal() {
  static const double f = 150.0 / std::tan(kHorizontalFovDegrees / 2.0 * kDegToRad);
  return f;
}

std::optional<std::array<double, 2>> pixel_of(const Vec3& c) {
  if (c.z() < 0.05) {
    return std::nullopt;
  }
  return std::array<double, 2>{150.0 + focal() * c.x() / c.z(), 150.0 - focal() * c.y() / c.z()};
}

std::array<double, 2> bbox_centre(const AlfredBbox& b) {
  return {0.5 * (b[0] + b[2] + 1), 0.5 * (b[1] - 1 + b[3])};
}

CentreRay ray_through(const AgentState& agent, double u, double v) {
  const Mat3 axes = agent.camera_axes();  // right, up, forward
  return CentreRay{agent.camera_position(), axes.col(0) * (u - 150.0) / focal() -
                                                axes.col(1) * (v - 150.0) / focal() + axes.col(2)};
}

namespace {

// Whether the image's border may cut the bbox (ALFRED's rows are one-based).
bool at_border(const AlfredBbox& b) {
  return b[0] <= 0 || b[1] <= 1 || b[2] >= kFrameWidth - 1 || b[3] >= kFrameHeight;
}

}  // namespace

std::optional<CentreRay> centre_ray(const AgentState& agent, const AlfredBbox& b) {
  if (at_border(b)) {
    return std::nullopt;
  }
  const auto [u, v] = bbox_centre(b);
  return ray_through(agent, u, v);
}

std::optional<Vec3> on_plane_from_bbox(double y, const AgentState& agent, const AlfredBbox& b) {
  const auto r = centre_ray(agent, b);
  if (!r || r->ray.y() > -1e-6) {
    return std::nullopt;
  }
  const double t = (y - r->eye.y()) / r->ray.y();
  return t > 0.0 ? std::optional<Vec3>(r->eye + t * r->ray) : std::nullopt;
}

namespace {

// With `hidden_below`, the recorded bbox's bottom row hides what projects below it.
template <typename Points>
double bbox_iou_of_points(const Points& points, const AgentState& agent, const AlfredBbox& recorded,
                          bool hidden_below = false) {
  const Vec3 camera = agent.camera_position();
  const Mat3 axes = agent.camera_axes();
  double u0 = 1e9;
  double v0 = 1e9;
  double u1 = -1e9;
  double v1 = -1e9;
  for (const Vec3& point : points) {
    const auto pixel = pixel_of(axes.transpose() * (point - camera));
    if (!pixel) {
      return -1.0;
    }
    const auto [u, v] = *pixel;
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  u0 = std::clamp(u0, 0.0, 300.0);
  u1 = std::clamp(u1, 0.0, 300.0);
  v0 = std::clamp(v0, 0.0, 300.0);
  v1 = std::clamp(v1, 0.0, 300.0);
  // ALFRED's bbox is [minCol, minRow + 1, maxCol, maxRow + 1] of inclusive pixels.
  const double r0 = recorded[0];
  const double r1 = recorded[2] + 1.0;
  const double s0 = recorded[1] - 1.0;
  const double s1 = recorded[3];
  if (hidden_below) {
    if (v1 < s1) {
      return -1.0;
    }
    v1 = std::max(v0, s1);
  }
  const double iw = std::max(0.0, std::min(u1, r1) - std::max(u0, r0));
  const double ih = std::max(0.0, std::min(v1, s1) - std::max(v0, s0));
  const double both = iw * ih;
  const double either = (u1 - u0) * (v1 - v0) + (r1 - r0) * (s1 - s0) - both;
  return either > 0.0 ? both / either : 0.0;
}

}  // namespace

double projected_bbox_iou(const OrientedBox& box, const AgentState& agent,
                          const AlfredBbox& recorded) {
  return bbox_iou_of_points(box.corners(), agent, recorded);
}

double projected_points_iou(const std::vector<Vec3>& points, const AgentState& agent,
                            const AlfredBbox& recorded) {
  return bbox_iou_of_points(points, agent, recorded);
}

bool hidden_below(const AlfredBbox& b) {
  return !at_border(b) && (b[2] - b[0] + 1) >= kMinHiddenAspect * (b[3] - b[1] + 1);
}

double projected_bbox_iou_hidden_below(const OrientedBox& box, const AgentState& agent,
                                       const AlfredBbox& recorded) {
  return bbox_iou_of_points(box.corners(), agent, recorded, true);
}

}  // namespace hlsm
