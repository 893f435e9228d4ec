#include "hlsm/sim/render/mesh.h"

#include <algorithm>
#include <cmath>

#include "hlsm/sim/scene/receptacle_rules.h"

namespace hlsm {

Shape shape_of(std::string_view type) {
  // A chair as its seat (its box, lowered to the seat, reaches up to the backrest).
  if (is_surface_type(type) || type == "Chair") {
    return Shape::kSlab;
  }
  if (type == "Pot" || type == "Bowl" || type == "Cup" || type == "Mug") {
    return Shape::kOpenCylinder;
  }
  if (type == "Sink" || type == "SinkBasin" || type == "Bathtub" || type == "BathtubBasin" ||
      type == "Pan" || type == "GarbageCan" || type == "LaundryHamper") {
    return Shape::kBasin;
  }
  if (type == "Apple" || type == "Tomato" || type == "Potato" || type == "Egg" ||
      type == "Lettuce" || type == "BasketBall") {
    return Shape::kEllipsoid;
  }
  if (type == "Plate" || type == "CD" || type == "Candle" || type == "SoapBottle" ||
      type == "SprayBottle" || type == "WineBottle" || type == "Glassbottle" || type == "Vase" ||
      type == "PepperShaker" || type == "SaltShaker" || type == "ToiletPaper") {
    return Shape::kCylinder;
  }
  // Slices of round things are discs: the cylinder along their thin axis (mask IoU of
  // apple slices 0.29 -> 0.32, tomato slices 0.16 -> 0.19; potato slices, oval, lose).
  if (type == "AppleSliced" || type == "TomatoSliced" || type == "LettuceSliced") {
    return Shape::kCylinder;
  }
  return Shape::kBox;
}

void add_quad(std::vector<Vertex>* out, const std::array<Vec3, 4>& p, const Vec3& normal,
              std::int32_t instance, std::int32_t cls) {
  const int order[6] = {0, 1, 2, 0, 2, 3};
  for (int k : order) {
    Vertex v;
    for (int a = 0; a < 3; ++a) {
      v.position[a] = static_cast<float>(p[k][a]);
      v.normal[a] = static_cast<float>(normal[a]);
    }
    v.instance = instance;
    v.cls = cls;
    out->push_back(v);
  }
}

void add_box(std::vector<Vertex>* out, const OrientedBox& box, std::int32_t instance,
             std::int32_t cls, const Vec3& open_face, const Vec3& also_open) {
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const Vec3 n = sign * box.axes.col(axis);
      if ((!open_face.isZero() && n.dot(open_face) > 0.7) ||
          (!also_open.isZero() && n.dot(also_open) > 0.7)) {
        continue;
      }
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      const Vec3 c = box.center + n * box.half_extents[axis];
      const Vec3 du = box.axes.col(u) * box.half_extents[u];
      const Vec3 dv = box.axes.col(v) * box.half_extents[v];
      add_quad(out, {c - du - dv, c + du - dv, c + du + dv, c - du + dv}, n, instance, cls);
    }
  }
}

namespace {

// A point of the unit sphere at ring i (0 at the bottom pole) and segment j.
Vec3 unit_sphere_point(int i, int j) {
  const double polar = M_PI * i / kEllipsoidRings;
  const double around = 2.0 * M_PI * j / kRoundSegments;
  return Vec3(std::sin(polar) * std::cos(around), -std::cos(polar),
              std::sin(polar) * std::sin(around));
}

// Containers stand upright; other shapes run along the axis with the roundest section,
// the most upright one among near equals (a squat candle stands).
int cylinder_axis(const OrientedBox& box, bool open_top) {
  const Vec3& h = box.half_extents;
  int axis = 1;
  double best = 1e30;
  for (int a = 0; a < 3; ++a) {
    const double b = h[(a + 1) % 3];
    const double c = h[(a + 2) % 3];
    const double upright = std::abs(box.axes(1, a));
    const double unlike = open_top ? 0.0 : std::abs(b - c) / std::max({b, c, 1e-6});
    const double score = unlike - 0.05 * upright;
    if (score < best) {
      best = score;
      axis = a;
    }
  }
  return axis;
}

// A point of the cylinder along `axis` inscribed in half extents `h`, in the box's frame:
// `angle` around the axis, `along` (-1 … 1) of the way from one end to the other.
Vec3 cylinder_point(const Vec3& h, int axis, double angle, double along) {
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  Vec3 p;
  p[axis] = along * h[axis];
  p[u] = std::cos(angle) * h[u];
  p[v] = std::sin(angle) * h[v];
  return p;
}

}  // namespace

void add_ellipsoid(std::vector<Vertex>* out, const OrientedBox& box, std::int32_t instance,
                   std::int32_t cls) {
  const Vec3& h = box.half_extents;
  for (int i = 0; i < kEllipsoidRings; ++i) {
    for (int j = 0; j < kRoundSegments; ++j) {
      const std::array<Vec3, 4> u = {unit_sphere_point(i, j), unit_sphere_point(i + 1, j),
                                     unit_sphere_point(i + 1, j + 1), unit_sphere_point(i, j + 1)};
      std::array<Vec3, 4> p;
      for (int k = 0; k < 4; ++k) {
        p[k] = box.to_world(u[k].cwiseProduct(h));
      }
      // The ellipsoid's normal at the facet's middle.
      const Vec3 mid = (u[0] + u[1] + u[2] + u[3]) / 4.0;
      const Vec3 normal = (box.axes * mid.cwiseQuotient(h.cwiseMax(1e-6))).normalized();
      add_quad(out, p, normal, instance, cls);
    }
  }
}

void add_cylinder(std::vector<Vertex>* out, const OrientedBox& box, std::int32_t instance,
                  std::int32_t cls, bool open_top) {
  const Vec3& h = box.half_extents;
  const int axis = cylinder_axis(box, open_top);
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  const auto local = [&](double angle, double along) {
    return cylinder_point(h, axis, angle, along);
  };
  const Vec3 up = box.axes.col(axis);
  for (int j = 0; j < kRoundSegments; ++j) {
    const double a0 = 2.0 * M_PI * j / kRoundSegments;
    const double a1 = 2.0 * M_PI * (j + 1) / kRoundSegments;
    const double am = 0.5 * (a0 + a1);
    Vec3 radial;
    radial[axis] = 0.0;
    radial[u] = std::cos(am) / std::max(h[u], 1e-6);
    radial[v] = std::sin(am) / std::max(h[v], 1e-6);
    add_quad(out,
             {box.to_world(local(a0, -1)), box.to_world(local(a1, -1)), box.to_world(local(a1, 1)),
              box.to_world(local(a0, 1))},
             (box.axes * radial).normalized(), instance, cls);
    for (double end : {-1.0, 1.0}) {
      const Vec3 n = end * up;
      if (open_top && n.y() > 0.0) {
        continue;
      }
      Vec3 centre = Vec3::Zero();
      centre[axis] = end * h[axis];
      add_quad(out,
               {box.to_world(centre), box.to_world(local(a0, end)), box.to_world(local(a1, end)),
                box.to_world(centre)},
               n, instance, cls);
    }
  }
}

std::vector<Vec3> outline_points(const OrientedBox& box, Shape shape) {
  const Vec3& h = box.half_extents;
  std::vector<Vec3> points;
  if (shape == Shape::kEllipsoid) {
    points.push_back(box.to_world(Vec3(0.0, -h.y(), 0.0)));
    points.push_back(box.to_world(Vec3(0.0, h.y(), 0.0)));
    for (int i = 1; i < kEllipsoidRings; ++i) {
      for (int j = 0; j < kRoundSegments; ++j) {
        points.push_back(box.to_world(unit_sphere_point(i, j).cwiseProduct(h)));
      }
    }
    return points;
  }
  if (shape == Shape::kCylinder || shape == Shape::kOpenCylinder) {
    const int axis = cylinder_axis(box, shape == Shape::kOpenCylinder);
    for (double end : {-1.0, 1.0}) {
      for (int j = 0; j < kRoundSegments; ++j) {
        points.push_back(
            box.to_world(cylinder_point(h, axis, 2.0 * M_PI * j / kRoundSegments, end)));
      }
    }
    return points;
  }
  const auto corners = box.corners();
  return {corners.begin(), corners.end()};
}

}  // namespace hlsm
