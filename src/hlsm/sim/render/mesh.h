#pragma once
// The renderer's shapes: which one each object type is drawn as, and their triangle meshes
// (boxes, optionally open on one side; ellipsoids for round objects and cylinders for
// round-sectioned ones) as vertex lists.

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "hlsm/core/geometry.h"

namespace hlsm {

struct Vertex {
  float position[3];
  float normal[3];
  std::int32_t instance;
  std::int32_t cls;
};

// Two triangles over the corners p[0..3] in order.
void add_quad(std::vector<Vertex>* out, const std::array<Vec3, 4>& p, const Vec3& normal,
              std::int32_t instance, std::int32_t cls);

// The six faces of a box, without those facing `open_face` and `also_open` where they are
// non-zero (an open container shows its inside).
void add_box(std::vector<Vertex>* out, const OrientedBox& box, std::int32_t instance,
             std::int32_t cls, const Vec3& open_face, const Vec3& also_open = Vec3::Zero());

// The ellipsoid inscribed in the box (apples, tomatoes, eggs).
void add_ellipsoid(std::vector<Vertex>* out, const OrientedBox& box, std::int32_t instance,
                   std::int32_t cls);

// The cylinder inscribed in the box along its axis whose two other half extents are the
// most alike (a bottle's length, a plate's thickness); with `open_top`, without the cap
// that faces up (a mug, a pot, a bowl shows what is in it), then upright.
void add_cylinder(std::vector<Vertex>* out, const OrientedBox& box, std::int32_t instance,
                  std::int32_t cls, bool open_top);

// Furniture whose box encloses what stands on or in it is drawn as what it is: a slab
// (counters, tables, shelves: the top 4 cm of the box), an open-topped basin (sinks,
// bathtubs, pots, bowls, cups, open drawers), or a box without its front while open
// (fridges, cabinets, microwaves, safes); round objects as the ellipsoid in their box,
// round-sectioned ones as the cylinder in it (open-topped for pots, bowls, cups and mugs);
// everything else as its box.
enum class Shape { kBox, kSlab, kBasin, kEllipsoid, kCylinder, kOpenCylinder };

Shape shape_of(std::string_view type);

// Points whose projection bounds the drawn shape's: a box's corners, the rims of a
// cylinder, the rings and poles of an ellipsoid (others: their box's corners).
std::vector<Vec3> outline_points(const OrientedBox& box, Shape shape);

// Segments around an ellipsoid or a cylinder, and rings of an ellipsoid.
inline constexpr int kRoundSegments = 16;
inline constexpr int kEllipsoidRings = 8;

}  // namespace hlsm
