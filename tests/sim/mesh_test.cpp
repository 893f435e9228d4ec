// The renderer's meshes: every vertex on the shape inscribed in the box, cylinders along
// the axis whose cross-section is round, open tops without an upward cap.

#include "hlsm/sim/render/mesh.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace hlsm {
namespace {

OrientedBox turned_box(const Vec3& half_extents) {
  OrientedBox box = OrientedBox::axis_aligned(Vec3(1.0, 0.9, -2.0), half_extents);
  box.axes = yaw_rotation(30.0);
  return box;
}

Vec3 local_of(const OrientedBox& box, const Vertex& v) {
  return box.to_local(Vec3(v.position[0], v.position[1], v.position[2]));
}

TEST(Mesh, EllipsoidVerticesLieOnTheInscribedEllipsoid) {
  const OrientedBox box = turned_box(Vec3(0.05, 0.04, 0.06));
  std::vector<Vertex> mesh;
  add_ellipsoid(&mesh, box, 3, 7);
  ASSERT_EQ(mesh.size(), static_cast<std::size_t>(6 * kRoundSegments * kEllipsoidRings));
  for (const Vertex& v : mesh) {
    const Vec3 p = local_of(box, v).cwiseQuotient(box.half_extents);
    EXPECT_NEAR(p.norm(), 1.0, 1e-5);
    EXPECT_EQ(v.instance, 3);
    EXPECT_EQ(v.cls, 7);
  }
}

TEST(Mesh, CylinderRunsAlongTheAxisWithTheRoundSection) {
  // A bottle lying along its box's x: the y-z section is round.
  const OrientedBox box = turned_box(Vec3(0.15, 0.04, 0.04));
  std::vector<Vertex> mesh;
  add_cylinder(&mesh, box, 1, 1, false);
  double max_x = 0.0;
  for (const Vertex& v : mesh) {
    const Vec3 p = local_of(box, v);
    max_x = std::max(max_x, std::abs(p.x()));
    EXPECT_LE(std::hypot(p.y() / 0.04, p.z() / 0.04), 1.0 + 1e-5);
  }
  EXPECT_NEAR(max_x, 0.15, 1e-6);
}

TEST(Mesh, AnOpenTopCylinderHasNoUpwardCap) {
  const OrientedBox box = turned_box(Vec3(0.05, 0.05, 0.05));
  std::vector<Vertex> open;
  std::vector<Vertex> closed;
  add_cylinder(&open, box, 1, 1, true);
  add_cylinder(&closed, box, 1, 1, false);
  EXPECT_EQ(closed.size() - open.size(), static_cast<std::size_t>(6 * kRoundSegments));
  for (const Vertex& v : open) {
    EXPECT_LT(v.normal[1], 0.99f) << "a face looks up";
  }
}

// The calibration judges a shape by the bbox of its outline's projection: along any
// direction, the outline reaches exactly as far as the drawn mesh does.
TEST(Mesh, OutlinePointsReachAsFarAsTheDrawnMesh) {
  const OrientedBox box = turned_box(Vec3(0.03, 0.06, 0.03));
  const auto reach = [](const std::vector<Vec3>& points, const Vec3& d) {
    double most = -1e30;
    for (const Vec3& p : points) {
      most = std::max(most, p.dot(d));
    }
    return most;
  };
  for (const Shape shape : {Shape::kEllipsoid, Shape::kCylinder, Shape::kOpenCylinder}) {
    std::vector<Vertex> mesh;
    if (shape == Shape::kEllipsoid) {
      add_ellipsoid(&mesh, box, 1, 1);
    } else {
      add_cylinder(&mesh, box, 1, 1, shape == Shape::kOpenCylinder);
    }
    std::vector<Vec3> vertices;
    for (const Vertex& v : mesh) {
      vertices.emplace_back(v.position[0], v.position[1], v.position[2]);
    }
    const std::vector<Vec3> outline = outline_points(box, shape);
    for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(1, 1, 1).normalized(),
                          Vec3(-0.3, 0.2, 0.9).normalized()}) {
      EXPECT_NEAR(reach(outline, d), reach(vertices, d), 1e-6) << static_cast<int>(shape);
    }
  }
  // A cylinder's outline is narrower than its box's corners on the diagonal; a box's is them.
  const Vec3 diagonal = box.axes * Vec3(1, 0, 1).normalized();
  const auto corners = box.corners();
  const std::vector<Vec3> corner_list(corners.begin(), corners.end());
  EXPECT_LT(reach(outline_points(box, Shape::kCylinder), diagonal),
            reach(corner_list, diagonal) - 0.01);
  EXPECT_EQ(outline_points(box, Shape::kBox).size(), 8U);
}

}  // namespace
}  // namespace hlsm
