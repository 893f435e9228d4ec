#include "hlsm/sim/render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include "hlsm/core/error.h"
#include "hlsm/core/ontology.h"
#include "hlsm/sim/render/mesh.h"
#include "hlsm/sim/scene/receptacle_rules.h"

namespace hlsm {

namespace {

constexpr double kNear = 0.05;
constexpr double kFar = 30.0;
constexpr double kAboveFloor = 0.002;  // how far above the floor shapes' bottoms are drawn

constexpr char kVertexShader[] = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in int instance;
layout(location = 3) in int cls;
uniform mat4 view;
uniform mat4 projection;
out float view_depth;
out float phase;
flat out int v_instance;
flat out vec3 v_color;
flat out float v_contrast;
uint hash(uint x) {
  x ^= x >> 16; x *= 0x7feb352dU; x ^= x >> 15; x *= 0x846ca68bU; x ^= x >> 16;
  return x;
}
float unit(uint x) { return float(hash(x) & 0xffffU) / 65535.0; }
void main() {
  // Everything but the pattern is constant over a face, so it is computed per vertex:
  // a colour per class with per-instance variation, lit by a sun and the sky.
  uint c = uint(cls);
  uint i = uint(instance + 7);
  vec3 base = vec3(unit(c * 3U + 1U), unit(c * 3U + 2U), unit(c * 3U + 3U)) * 0.75 + 0.15;
  base *= 0.8 + 0.4 * unit(i * 5U + 11U);
  base = clamp(base + (vec3(unit(i * 7U), unit(i * 13U), unit(i * 17U)) - 0.5) * 0.12, 0.0, 1.0);
  vec3 sun = normalize(vec3(0.35, 0.85, 0.4));
  float light = 0.42 + 0.45 * max(dot(normal, sun), 0.0) + 0.13 * (0.5 + 0.5 * normal.y);
  v_color = base * light;
  v_contrast = 0.1 + 0.15 * unit(c * 41U + 3U);
  // A stripe pattern per class: its own scale and direction over the world.
  float scale = 3.0 + 9.0 * unit(c * 19U + 5U);
  vec3 dir = normalize(vec3(unit(c * 23U), unit(c * 29U), unit(c * 31U)) - 0.5 + 1e-3);
  phase = dot(position, dir) * scale + 6.2831 * unit(i * 43U);
  v_instance = instance;
  vec4 v = view * vec4(position, 1.0);
  view_depth = -v.z;
  gl_Position = projection * v;
}
)";

constexpr char kFragmentShader[] = R"(#version 330 core
in float view_depth;
in float phase;
flat in int v_instance;
flat in vec3 v_color;
flat in float v_contrast;
layout(location = 0) out vec4 color;
layout(location = 1) out int instance_out;
layout(location = 2) out float depth_out;
void main() {
  float pattern = 1.0 - v_contrast + v_contrast * sin(phase);
  color = vec4(clamp(v_color * pattern, 0.0, 1.0), 1.0);
  instance_out = v_instance;
  depth_out = view_depth;
}
)";

// A rectangle of a slab's footprint in the slab's own frame: x0 x1 z0 z1.
using Rect = std::array<double, 4>;

// The bounding rectangle, in the slab's frame, of the given world points; kept if it
// overlaps the slab.
void add_cut(const OrientedBox& slab, const std::vector<Vec3>& corners, std::vector<Rect>* cut) {
  double lo[2] = {1e30, 1e30};
  double hi[2] = {-1e30, -1e30};
  for (const Vec3& c : corners) {
    const Vec3 l = slab.to_local(c);
    lo[0] = std::min(lo[0], l.x());
    hi[0] = std::max(hi[0], l.x());
    lo[1] = std::min(lo[1], l.z());
    hi[1] = std::max(hi[1], l.z());
  }
  if (hi[0] > -slab.half_extents.x() && lo[0] < slab.half_extents.x() &&
      hi[1] > -slab.half_extents.z() && lo[1] < slab.half_extents.z()) {
    cut->push_back({lo[0], hi[0], lo[1], hi[1]});
  }
}

// What a counter's or table's slab is cut around, and the basins open cabinets under them
// lose their top to: the scene's statics that other statics' shapes depend on.
struct SlabCuts {
  std::vector<OrientedBox> basins;  // sinks set in a counter; what stands where its box reaches
  std::vector<OrientedBox>
      bases;  // the scene's closed cabinets and drawers, which counters stand on
  std::vector<OrientedBox> fridges;           // the floor in front of them is free
  std::vector<OrientedBox> sink_basins;       // open cabinets under them have no top
  std::vector<std::array<int, 2>> navigable;  // sorted
  // The floor cuts of each static slab, by object id: they depend on the scene alone.
  mutable std::map<std::string, std::vector<Rect>> floor_cuts;
};

// How far a counter top reaches out over the fronts of the cabinets it stands on.
constexpr double kCounterOverhang = 0.03;

// How far the box `b` lies beyond the edge [lo, hi] (along `along`, at `edge` on the other
// axis, facing `dir`); nullopt where it is not in front of the edge or lies further than
// `within`.
std::optional<double> distance_beyond(const OrientedBox& b, int along, double lo, double hi,
                                      double edge, double dir, double within) {
  const int across = 2 - along;  // x (0) <-> z (2)
  double min_a = 1e30;
  double max_a = -1e30;
  double near = 1e30;
  for (const Vec3& c : b.corners()) {
    min_a = std::min(min_a, c[along]);
    max_a = std::max(max_a, c[along]);
    near = std::min(near, dir * (c[across] - edge));
  }
  if (max_a <= lo || min_a >= hi || near < -1e-3 || near > within) {
    return std::nullopt;
  }
  return near;
}

// A fridge stands on the floor beside the counters: the floor before it is free up to
// its front, though the cells just before it are not navigable (an L-shaped counter's box
// may reach out in front of the fridge, and its slab would hide the fridge's shelves).
constexpr double kFridgeFrontReach = 0.3;

// How far beyond the edge [lo, hi] (along `along`, at `edge` on the other axis, facing
// `dir`) the floor reaches before the nearest base under the slab, less the overhang, or,
// with no base within a cell, before a fridge; 0 where neither lies near.
double floor_beyond(const OrientedBox& slab, const SlabCuts& cuts, int along, double lo, double hi,
                    double edge, double dir) {
  constexpr double kCell = 0.25;
  std::optional<double> reach;
  for (const OrientedBox& b : cuts.bases) {
    const Vec3 under = slab.to_local(b.center);
    if (b.max_y() > slab.max_y() + 0.02 || b.max_y() < slab.min_y() - 0.6 ||
        std::abs(under.x()) > slab.half_extents.x() ||
        std::abs(under.z()) > slab.half_extents.z()) {
      continue;
    }
    if (const auto near = distance_beyond(b, along, lo, hi, edge, dir, kCell)) {
      const double d = std::max(0.0, *near - kCounterOverhang);
      reach = reach ? std::min(*reach, d) : d;
    }
  }
  if (reach) {
    return *reach;
  }
  for (const OrientedBox& b : cuts.fridges) {
    if (const auto near = distance_beyond(b, along, lo, hi, edge, dir, kFridgeFrontReach)) {
      reach = reach ? std::min(*reach, *near) : *near;
    }
  }
  return reach.value_or(0.0);
}

// The navigable floor cells under a slab, as holes: where the agent can stand there is no
// counter top. (An L-shaped counter's metadata box spans the floor inside the L; without
// the cut it would be drawn as a table over the kitchen.) A hole reaches on to the front of
// the cabinets the counter stands on, less its overhang: the cells next to the agent's are
// not free, yet the top ends at the cabinets' fronts and the drawers below it show.
void add_floor_cuts(const OrientedBox& slab, const SlabCuts& cuts, std::vector<Rect>* cut) {
  double min_x = 1e30;
  double max_x = -1e30;
  double min_z = 1e30;
  double max_z = -1e30;
  for (const Vec3& c : slab.corners()) {
    min_x = std::min(min_x, c.x());
    max_x = std::max(max_x, c.x());
    min_z = std::min(min_z, c.z());
    max_z = std::max(max_z, c.z());
  }
  constexpr double kHalf = 0.125;
  const double y = slab.center.y();
  for (int i = static_cast<int>(std::floor((min_x - kHalf) / 0.25));
       i <= static_cast<int>(std::ceil((max_x + kHalf) / 0.25)); ++i) {
    for (int k = static_cast<int>(std::floor((min_z - kHalf) / 0.25));
         k <= static_cast<int>(std::ceil((max_z + kHalf) / 0.25)); ++k) {
      if (!std::binary_search(cuts.navigable.begin(), cuts.navigable.end(),
                              std::array<int, 2>{i, k})) {
        continue;
      }
      double x0 = i * 0.25 - kHalf;
      double x1 = i * 0.25 + kHalf;
      double z0 = k * 0.25 - kHalf;
      double z1 = k * 0.25 + kHalf;
      const double wx0 = floor_beyond(slab, cuts, 2, z0, z1, x0, -1.0);
      const double wx1 = floor_beyond(slab, cuts, 2, z0, z1, x1, 1.0);
      const double wz0 = floor_beyond(slab, cuts, 0, x0, x1, z0, -1.0);
      const double wz1 = floor_beyond(slab, cuts, 0, x0, x1, z1, 1.0);
      x0 -= wx0;
      x1 += wx1;
      z0 -= wz0;
      z1 += wz1;
      add_cut(slab, {Vec3(x0, y, z0), Vec3(x1, y, z0), Vec3(x0, y, z1), Vec3(x1, y, z1)}, cut);
    }
  }
}

// Sorted, without near-duplicates.
void unique_edges(std::vector<double>* v) {
  std::sort(v->begin(), v->end());
  v->erase(std::unique(v->begin(), v->end(), [](double a, double b) { return b - a < 1e-6; }),
           v->end());
}

// The slab of a counter or table with holes cut out (sinks, the floor the agent walks
// on): the footprint is split on the holes' edges, pieces under a hole are left out, and
// the rest is merged into runs along x.
void add_slab(std::vector<Vertex>* out, const OrientedBox& slab, const std::vector<Rect>& cut,
              std::int32_t instance, std::int32_t cls) {
  if (cut.empty()) {
    add_box(out, slab, instance, cls, Vec3::Zero());
    return;
  }
  std::vector<double> xs = {-slab.half_extents.x(), slab.half_extents.x()};
  std::vector<double> zs = {-slab.half_extents.z(), slab.half_extents.z()};
  for (const Rect& c : cut) {
    xs.push_back(std::clamp(c[0], xs[0], xs[1]));
    xs.push_back(std::clamp(c[1], xs[0], xs[1]));
    zs.push_back(std::clamp(c[2], zs[0], zs[1]));
    zs.push_back(std::clamp(c[3], zs[0], zs[1]));
  }
  unique_edges(&xs);
  unique_edges(&zs);
  auto emit = [&](double x0, double x1, double z0, double z1) {
    OrientedBox piece = slab;
    piece.center = slab.to_world(Vec3((x0 + x1) / 2, 0.0, (z0 + z1) / 2));
    piece.half_extents.x() = (x1 - x0) / 2;
    piece.half_extents.z() = (z1 - z0) / 2;
    add_box(out, piece, instance, cls, Vec3::Zero());
  };
  for (std::size_t k = 0; k + 1 < zs.size(); ++k) {
    const double cz = (zs[k] + zs[k + 1]) / 2;
    std::size_t run = xs.size();  // start of the current run of solid pieces
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
      const double cx = (xs[i] + xs[i + 1]) / 2;
      const bool in_hole = std::any_of(cut.begin(), cut.end(), [&](const Rect& c) {
        return cx > c[0] && cx < c[1] && cz > c[2] && cz < c[3];
      });
      if (!in_hole && run == xs.size()) {
        run = i;
      }
      if (in_hole && run != xs.size()) {
        emit(xs[run], xs[i], zs[k], zs[k + 1]);
        run = xs.size();
      }
    }
    if (run != xs.size()) {
      emit(xs[run], xs.back(), zs[k], zs[k + 1]);
    }
  }
}

// An open door: a 3 cm panel as wide as the front, turned 90 degrees outwards on the hinge
// edge.
OrientedBox open_door(const SimObject& o) {
  const OrientedBox& b = o.box;
  const Vec3 front = o.front.normalized();
  const Vec3 hinge = o.hinge.normalized();
  const double depth = b.half_extent_along(front);
  const double width = b.half_extent_along(hinge);
  const double half_height = b.half_extent_along(Vec3::UnitY());
  const Vec3 edge = b.center + front * depth + hinge * width;  // the hinge, on the front face
  OrientedBox door;
  door.axes.col(0) = front;
  door.axes.col(1) = Vec3::UnitY();
  door.axes.col(2) = front.cross(Vec3::UnitY()).normalized();
  door.half_extents = Vec3(width, half_height, 0.015);
  door.center = edge + front * width + hinge * 0.015;
  return door;
}

// A faucet's box takes in its handles; its spout, what ALFRED's masks show, fills a part of
// it: towards the back, away from its basin, as fitted to 1,864 recorded faucet bboxes of
// train and valid_seen (bbox IoU 0.31 for the whole box, 0.50 for this part).
constexpr double kFaucetBack = 0.3;   // centre moved back, in half extents
constexpr double kFaucetDepth = 0.4;  // part of the box kept along the basin's direction
constexpr double kFaucetHeight = 0.6;
constexpr double kFaucetWidth = 0.8;

// ALFRED toggles no bathtub's faucet, so no recorded bbox shows one; a bathtub's spout is a
// pipe from the wall, not the sink faucet's block, and ALFRED's frames see the bathtub's
// bottom beside it. Drawn kBathtubSpoutHeight high and kBathtubSpoutWidth wide of the sink
// faucet's part.
constexpr double kBathtubSpoutHeight = 0.5;
constexpr double kBathtubSpoutWidth = 0.3;

OrientedBox faucet_spout(const OrientedBox& box, const Vec3& basin, bool bathtub) {
  Vec3 fwd = basin - box.center;
  fwd.y() = 0.0;
  if (fwd.norm() < 1e-6) {
    return box;
  }
  fwd.normalize();
  const Vec3 side = Vec3::UnitY().cross(fwd).normalized();
  OrientedBox spout;
  spout.axes.col(0) = fwd;
  spout.axes.col(1) = Vec3::UnitY();
  spout.axes.col(2) = side;
  spout.center = box.center - fwd * kFaucetBack * box.half_extent_along(fwd);
  spout.half_extents = Vec3(kFaucetDepth * box.half_extent_along(fwd),
                            kFaucetHeight * box.half_extent_along(Vec3::UnitY()),
                            kFaucetWidth * box.half_extent_along(side));
  if (bathtub) {
    spout.half_extents.y() *= kBathtubSpoutHeight;
    spout.half_extents.z() *= kBathtubSpoutWidth;
  }
  return spout;
}

// A television's box takes in its stand's foot, a desktop computer's its keyboard and
// stand; the screen, what stands between the wall and the room, is a panel through the
// box's middle, kTvPanel thick (the whole box hides what stands behind the screen).
constexpr double kTvPanel = 0.05;

OrientedBox tv_panel(const OrientedBox& box) {
  OrientedBox panel = box;
  const int thin = box.half_extents.x() <= box.half_extents.z() ? 0 : 2;
  panel.half_extents[thin] = std::min(box.half_extents[thin], kTvPanel / 2.0);
  return panel;
}

// A house plant's box takes in its leaves, which ALFRED's frames see through: it is drawn
// as its pot, the bottom kPotHeight of the box, and
// a stem kStemWidth of its width up to the top.
constexpr double kPotHeight = 0.3;
constexpr double kStemWidth = 0.15;

void add_house_plant(std::vector<Vertex>* out, const OrientedBox& box, std::int32_t instance,
                     std::int32_t cls) {
  OrientedBox pot = box;
  pot.half_extents.y() = kPotHeight * box.half_extents.y();
  pot.center = box.center - box.axes.col(1) * (box.half_extents.y() - pot.half_extents.y());
  add_cylinder(out, pot, instance, cls, false);
  OrientedBox stem = box;
  stem.half_extents.x() *= kStemWidth;
  stem.half_extents.z() *= kStemWidth;
  add_cylinder(out, stem, instance, cls, false);
}

// A lamp's box takes in its shade, stem and base, and what lies beside its foot, under the
// shade, shows in ALFRED's frames: it is drawn as a round base, the
// bottom kLampBaseHeight of the box and kLampBaseWidth of its width, a stem kStemWidth wide
// and a round shade at the top. The shades' parts of the box, by type, are those whose
// masks best match valid_seen's recorded ones (mask IoU: desk lamps 0.56 -> 0.67 over 16,
// floor lamps 0.50 -> 0.66 over 13).
constexpr double kLampBaseHeight = 0.1;
constexpr double kLampBaseWidth = 0.6;
struct LampShade {
  double height;  // part of the box's height
  double width;   // part of its width
};
constexpr LampShade kDeskLampShade{0.5, 1.0};
constexpr LampShade kFloorLampShade{0.3, 0.8};

void add_lamp(std::vector<Vertex>* out, const OrientedBox& box, const LampShade& shade_part,
              std::int32_t instance, std::int32_t cls) {
  const Vec3 up = box.axes.col(1);
  // The part of `box` `height` and `width` of its size, at its bottom or top.
  const auto part = [&](double height, double width, double end) {
    OrientedBox p = box;
    p.half_extents = Vec3(width * box.half_extents.x(), height * box.half_extents.y(),
                          width * box.half_extents.z());
    p.center = box.center + up * end * (box.half_extents.y() - p.half_extents.y());
    return p;
  };
  add_cylinder(out, part(kLampBaseHeight, kLampBaseWidth, -1.0), instance, cls, false);
  add_cylinder(out, part(1.0, kStemWidth, 0.0), instance, cls, false);
  add_cylinder(out, part(shade_part.height, shade_part.width, 1.0), instance, cls, false);
}

// An open cabinet under a sink has no top: the sink's basin hangs into it, and ALFRED's
// frames see past the basin down into it (the sink itself is not drawn).
bool under_a_sink(const OrientedBox& box, const SlabCuts& cuts) {
  return std::any_of(cuts.sink_basins.begin(), cuts.sink_basins.end(), [&](const OrientedBox& b) {
    return footprints_overlap(box, b) && box.max_y() <= b.min_y() + 1e-3;
  });
}

void add_object_shape(std::vector<Vertex>* out, const SimObject& o, std::int32_t instance,
                      const SlabCuts& cuts) {
  const std::int32_t cls = class_index(o.type);
  // An open drawer shows what is in it from above, like a basin.
  const Shape shape = o.type == "Drawer" && o.is_open ? Shape::kBasin : shape_of(o.type);
  switch (shape) {
    case Shape::kSlab: {
      OrientedBox slab = o.box;
      const double thickness = std::min(0.02, slab.half_extents.y());
      slab.center += slab.axes.col(1) * (slab.half_extents.y() - thickness);
      slab.half_extents.y() = thickness;
      std::vector<Rect> cut;
      if (o.type == "CounterTop") {
        for (const OrientedBox& b : cuts.basins) {
          const auto corners = b.corners();
          add_cut(slab, std::vector<Vec3>(corners.begin(), corners.end()), &cut);
        }
      }
      if (o.is_static) {
        auto it = cuts.floor_cuts.find(o.id);
        if (it == cuts.floor_cuts.end()) {
          std::vector<Rect> floor;
          add_floor_cuts(slab, cuts, &floor);
          it = cuts.floor_cuts.emplace(o.id, std::move(floor)).first;
        }
        cut.insert(cut.end(), it->second.begin(), it->second.end());
      }
      add_slab(out, slab, cut, instance, cls);
      // The lower surfaces its box takes in (a desk's, under its hutch).
      for (double level : o.surface_levels) {
        OrientedBox lower = slab;
        lower.center.y() = level - thickness;
        add_slab(out, lower, cut, instance, cls);
      }
      return;
    }
    case Shape::kBasin:
      add_box(out, o.box, instance, cls, o.box.axes.col(1));
      return;
    case Shape::kEllipsoid:
      add_ellipsoid(out, o.box, instance, cls);
      return;
    case Shape::kCylinder:
    case Shape::kOpenCylinder:
      add_cylinder(out, o.box, instance, cls, shape == Shape::kOpenCylinder);
      return;
    case Shape::kBox: {
      if (o.type == "HousePlant") {
        add_house_plant(out, o.box, instance, cls);
        return;
      }
      if (o.type == "DeskLamp" || o.type == "FloorLamp") {
        add_lamp(out, o.box, o.type == "DeskLamp" ? kDeskLampShade : kFloorLampShade, instance,
                 cls);
        return;
      }
      if (o.type == "Television" || o.type == "Desktop") {
        add_box(out, tv_panel(o.box), instance, cls, Vec3::Zero());
        return;
      }
      const bool hinged =
          o.is_open && !o.front.isZero() &&
          (o.type == "Fridge" || o.type == "Cabinet" || o.type == "Microwave" || o.type == "Safe");
      // A coffee machine's box takes in the recess where a mug stands: it is drawn open
      // at the front so the mug shows.
      const bool open_front = hinged || (o.type == "CoffeeMachine" && !o.front.isZero());
      const bool open_top = o.type == "Cabinet" && o.is_open && under_a_sink(o.box, cuts);
      add_box(out, o.box, instance, cls, open_front ? o.front : Vec3::Zero(),
              open_top ? Vec3(Vec3::UnitY()) : Vec3::Zero());
      if (hinged && !o.hinge.isZero()) {
        add_box(out, open_door(o), instance, cls, Vec3::Zero());
      }
      return;
    }
  }
}

GLuint compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    throw Error(std::string("renderer: shader does not compile: ") + log);
  }
  return shader;
}

std::string egl_error(const char* what) {
  char code[16];
  std::snprintf(code, sizeof(code), "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string("renderer: ") + what + " (EGL error " + code +
         "). Headless rendering needs EGL and Mesa's OpenGL drivers: install libegl1, "
         "libegl-mesa0 and libgl1-mesa-dri (bash scripts/setup.sh does)";
}

// A run of vertices in a buffer, and the world-aligned bounds of their positions.
struct VertexRange {
  GLint first = 0;
  GLsizei count = 0;
  std::array<float, 3> lo = {0.0f, 0.0f, 0.0f};
  std::array<float, 3> hi = {0.0f, 0.0f, 0.0f};
};

// The vertices from `first` to the end.
VertexRange range_from(const std::vector<Vertex>& vertices, std::size_t first) {
  VertexRange r;
  r.first = static_cast<GLint>(first);
  r.count = static_cast<GLsizei>(vertices.size() - first);
  r.lo.fill(std::numeric_limits<float>::max());
  r.hi.fill(std::numeric_limits<float>::lowest());
  for (std::size_t k = first; k < vertices.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      r.lo[a] = std::min(r.lo[a], vertices[k].position[a]);
      r.hi[a] = std::max(r.hi[a], vertices[k].position[a]);
    }
  }
  return r;
}

// Whether no triangle of the range can reach a pixel: the corners of its bounds all lie
// beyond one plane of the clip volume (`clip`: projection times view, column-major), by a
// margin far above float rounding, so leaving it out changes no pixel.
bool outside_view(const VertexRange& r, const std::array<double, 16>& clip) {
  if (r.count == 0) {
    return true;
  }
  std::array<int, 6> beyond{};  // corners beyond -w <= x, x <= w, ... z <= w
  for (int corner = 0; corner < 8; ++corner) {
    double p[3];
    for (int a = 0; a < 3; ++a) {
      p[a] = ((corner >> a) & 1) != 0 ? r.hi[a] : r.lo[a];
    }
    double v[4];
    for (int row = 0; row < 4; ++row) {
      v[row] = clip[row] * p[0] + clip[4 + row] * p[1] + clip[8 + row] * p[2] + clip[12 + row];
    }
    for (int a = 0; a < 3; ++a) {
      const double margin = 1e-3 * (std::abs(v[a]) + std::abs(v[3])) + 1e-6;
      beyond[2 * a] += v[a] < -v[3] - margin ? 1 : 0;
      beyond[2 * a + 1] += v[a] > v[3] + margin ? 1 : 0;
    }
  }
  return std::find(beyond.begin(), beyond.end(), 8) != beyond.end();
}

// Draws in order, as runs of ranges from one buffer: the static buffer's or the frame's.
struct DrawList {
  struct Run {
    bool stream = false;
    std::vector<GLint> first;
    std::vector<GLsizei> count;
  };
  std::vector<Run> runs;

  void add(bool stream, const VertexRange& r) {
    if (r.count == 0) {
      return;
    }
    if (runs.empty() || runs.back().stream != stream) {
      runs.push_back({stream, {}, {}});
    }
    Run& run = runs.back();
    if (!run.first.empty() && run.first.back() + run.count.back() == r.first) {
      run.count.back() += r.count;  // adjacent in the buffer: one draw
    } else {
      run.first.push_back(r.first);
      run.count.push_back(r.count);
    }
  }
};

bool same_box(const OrientedBox& a, const OrientedBox& b) {
  return a.center == b.center && a.axes == b.axes && a.half_extents == b.half_extents;
}

// What a static object's drawn shape depends on of its own state, as it was uploaded: the
// static buffer's shape stands while the object matches it (toggling is kept too, should
// a look ever depend on it).
struct UploadedLook {
  std::string id;  // empty: not in the static buffer
  OrientedBox box;
  Vec3 front = Vec3::Zero();
  Vec3 hinge = Vec3::Zero();
  bool is_open = false;
  bool is_toggled = false;
  bool is_sliced = false;
  bool hidden = false;

  UploadedLook() = default;
  UploadedLook(const SimObject& o, bool now_hidden)
      : id(o.id),
        box(o.box),
        front(o.front),
        hinge(o.hinge),
        is_open(o.is_open),
        is_toggled(o.is_toggled),
        is_sliced(o.is_sliced),
        hidden(now_hidden) {}

  bool matches(const SimObject& o, bool now_hidden) const {
    return !id.empty() && is_open == o.is_open && is_toggled == o.is_toggled &&
           is_sliced == o.is_sliced && hidden == now_hidden && same_box(box, o.box) &&
           front == o.front && hinge == o.hinge && id == o.id;
  }
};

// What the objects' shapes depend on beside their own state, gathered each frame.
struct FrameContext {
  std::vector<char> hidden;             // held, or in or on what is held
  std::vector<const SimObject*> water;  // basins, for faucets
  std::vector<OrientedBox> surfaces;    // upright static surfaces, which appliances stand on
  std::vector<OrientedBox> basins;      // what counter tops are cut around

  // The boxes above, tagged by role: equal keys give the static objects equal shapes.
  std::pair<std::vector<OrientedBox>, std::vector<int>> key() const {
    std::pair<std::vector<OrientedBox>, std::vector<int>> k;
    const auto add = [&](const OrientedBox& b, int role) {
      k.first.push_back(b);
      k.second.push_back(role);
    };
    for (const OrientedBox& b : basins) {
      add(b, 0);
    }
    for (const OrientedBox& b : surfaces) {
      add(b, 1);
    }
    for (const SimObject* w : water) {
      add(w->box, w->type == "BathtubBasin" ? 3 : 2);
    }
    return k;
  }
};

bool same_key(const std::pair<std::vector<OrientedBox>, std::vector<int>>& a,
              const std::pair<std::vector<OrientedBox>, std::vector<int>>& b) {
  return a.second == b.second &&
         std::equal(a.first.begin(), a.first.end(), b.first.begin(), b.first.end(), same_box);
}

class GlRenderer : public Renderer {
 public:
  GlRenderer(int width, int height) : width_(width), height_(height) {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) {
      throw Error(egl_error("EGL has no eglGetPlatformDisplayEXT"));
    }
    // Surfaceless first (no display or device needed), then a device.
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0;
    EGLint minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor)) {
      display_ = get_platform_display(EGL_PLATFORM_DEVICE_EXT, EGL_DEFAULT_DISPLAY, nullptr);
      if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor)) {
        throw Error(egl_error("no EGL display can be initialised"));
      }
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      throw Error(egl_error("EGL cannot bind the OpenGL API"));
    }
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         3,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         3,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attributes);
    if (context_ == EGL_NO_CONTEXT) {
      throw Error(egl_error("no OpenGL 3.3 core context can be created"));
    }
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw Error(egl_error("the OpenGL context cannot be made current"));
    }
    device_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    setup_pipeline();
  }

  ~GlRenderer() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }

  std::string device() const override { return device_; }

  void set_scene(const SceneAsset& asset) override {
    static_stale_ = true;
    room_.clear();
    cuts_.navigable = asset.navigable;
    std::sort(cuts_.navigable.begin(), cuts_.navigable.end());
    cuts_.bases.clear();
    cuts_.fridges.clear();
    cuts_.sink_basins.clear();
    for (const StaticObject& o : asset.objects) {
      if (o.object_type == "Fridge") {
        cuts_.fridges.push_back(o.box);
      }
      if (o.object_type == "SinkBasin") {
        cuts_.sink_basins.push_back(o.box);
      }
      if (!o.is_open && (o.object_type == "Cabinet" || o.object_type == "Drawer")) {
        cuts_.bases.push_back(o.box);
      }
    }
    cuts_.floor_cuts.clear();
    const double floor = asset.floor_y;
    const double ceiling = asset.ceiling_y;
    floor_y_ = floor;
    const std::int32_t wall_class = class_index("Wall");
    for (const WallSegment& w : asset.walls) {
      const Vec3 a(w.x0, floor, w.z0);
      const Vec3 b(w.x1, floor, w.z1);
      const Vec3 up(0.0, ceiling - floor, 0.0);
      // Walls are seen from inside: draw both sides, each with its own normal.
      const Vec3 along = (b - a).normalized();
      const Vec3 n(-along.z(), 0.0, along.x());
      add_quad(&room_, {a, b, b + up, a + up}, n, kWallInstance, wall_class);
      add_quad(&room_, {b, a, a + up, b + up}, -n, kWallInstance, wall_class);
    }
    // Floor and ceiling: one quad each over the room's extent (walls hide what lies
    // beyond), so the floor continues under furniture.
    double min_x = 1e30;
    double min_z = 1e30;
    double max_x = -1e30;
    double max_z = -1e30;
    auto extend = [&](double x, double z) {
      min_x = std::min(min_x, x);
      max_x = std::max(max_x, x);
      min_z = std::min(min_z, z);
      max_z = std::max(max_z, z);
    };
    for (const WallSegment& w : asset.walls) {
      extend(w.x0, w.z0);
      extend(w.x1, w.z1);
    }
    for (const auto& c : asset.navigable) {
      extend(c[0] * 0.25 - 0.125, c[1] * 0.25 - 0.125);
      extend(c[0] * 0.25 + 0.125, c[1] * 0.25 + 0.125);
    }
    if (min_x > max_x) {
      return;
    }
    add_quad(&room_,
             {Vec3(min_x, floor, min_z), Vec3(min_x, floor, max_z), Vec3(max_x, floor, max_z),
              Vec3(max_x, floor, min_z)},
             Vec3::UnitY(), kFloorInstance, class_index("Floor"));
    add_quad(&room_,
             {Vec3(min_x, ceiling, min_z), Vec3(max_x, ceiling, min_z), Vec3(max_x, ceiling, max_z),
              Vec3(min_x, ceiling, max_z)},
             -Vec3::UnitY(), kCeilingInstance, class_index("Ceiling"));
  }

  void set_whole_scene_upload(bool whole) override { whole_scene_ = whole; }

  RenderedFrame render(const World& world) override {
    const FrameContext context = gather(world);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width_, height_);
    const float clear_color[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const GLint clear_instance[4] = {kNoInstance, 0, 0, 0};
    const float clear_depth[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, clear_color);
    glClearBufferiv(GL_COLOR, 1, clear_instance);
    glClearBufferfv(GL_COLOR, 2, clear_depth);
    glClear(GL_DEPTH_BUFFER_BIT);
    glUseProgram(program_);
    const std::array<double, 16> clip = set_camera(world.agent());
    if (whole_scene_) {
      draw_whole_scene(world, context);
    } else {
      draw_changes(world, context, clip);
    }
    return read_frame();
  }

 private:
  // What is held, the basins faucets run into, the surfaces appliances stand on, and what
  // a counter's slab is cut around: sinks set in it, and fridges, garbage cans and tables
  // standing where an L-shaped counter's box reaches.
  FrameContext gather(const World& world) {
    FrameContext c;
    const auto& objects = world.objects();
    c.hidden.assign(objects.size(), 0);
    if (world.held() >= 0) {
      c.hidden[world.held()] = 1;
      for (int k : world.contents(world.held())) {
        c.hidden[k] = 1;
      }
    }
    for (const SimObject& o : objects) {
      if (o.is_static && is_surface_type(o.type) && o.box.axes(1, 1) > 0.99) {
        c.surfaces.push_back(o.box);
      }
      if (o.type == "SinkBasin" || o.type == "Sink" || o.type == "Fridge" ||
          o.type == "GarbageCan" || o.type == "SideTable" || o.type == "DiningTable") {
        c.basins.push_back(o.box);
      }
      if (is_basin_type(o.type)) {
        c.water.push_back(&o);
      }
    }
    cuts_.basins = c.basins;
    return c;
  }

  // Object `i`'s shape, as drawn (nothing for what is held or sliced).
  void add_drawn_object(std::vector<Vertex>* vertices, const World& world, int i,
                        const FrameContext& context) const {
    const SimObject& o = world.objects()[i];
    // A shelving unit's box encloses its shelves, which are drawn as slabs of their own;
    // a sink's or bathtub's, its basin, which is what ALFRED's masks name.
    if (context.hidden[i] || o.is_sliced || o.type == "Floor" || o.type == "ShelvingUnit" ||
        ((o.type == "Sink" || o.type == "Bathtub") &&
         world.find(o.id + "|" + o.type + "Basin") >= 0)) {
      return;
    }
    if (o.type == "Faucet" && !context.water.empty()) {
      const SimObject* nearest = context.water.front();
      for (const SimObject* w : context.water) {
        if ((w->box.center - o.box.center).squaredNorm() <
            (nearest->box.center - o.box.center).squaredNorm()) {
          nearest = w;
        }
      }
      SimObject spout = o;
      spout.box = faucet_spout(o.box, nearest->box.center, nearest->type == "BathtubBasin");
      add_object_shape(vertices, spout, i + 1, cuts_);
      return;
    }
    // What reaches below the floor (a fridge's box) shows its bottom just above it: an
    // open fridge's inside is the fridge, not the floor. So does an appliance whose box
    // reaches into the counter it stands on (a microwave's front would show the slab).
    if (o.box.axes(1, 1) > 0.99) {
      double support = floor_y_;
      if (o.is_static && !is_surface_type(o.type)) {
        for (const OrientedBox& s : context.surfaces) {
          const Vec3 local = s.to_local(o.box.center);
          const double top = s.max_y();
          if (std::abs(local.x()) <= s.half_extents.x() &&
              std::abs(local.z()) <= s.half_extents.z() && top > o.box.min_y() &&
              top < o.box.center.y()) {
            support = std::max(support, top);
          }
        }
      }
      if (o.box.min_y() < support + kAboveFloor) {
        SimObject raised = o;
        const double top = raised.box.max_y();
        const double bottom = std::min(support + kAboveFloor, top);
        raised.box.center.y() = 0.5 * (top + bottom);
        raised.box.half_extents.y() = 0.5 * (top - bottom);
        add_object_shape(vertices, raised, i + 1, cuts_);
        return;
      }
    }
    add_object_shape(vertices, o, i + 1, cuts_);
  }

  // Objects first, the room's large quads last: hidden room pixels then fail the depth
  // test before shading. All in one buffer, uploaded now, drawn in one call.
  void draw_whole_scene(const World& world, const FrameContext& context) {
    stream_.clear();
    for (int i = 0; i < static_cast<int>(world.objects().size()); ++i) {
      add_drawn_object(&stream_, world, i, context);
    }
    stream_.insert(stream_.end(), room_.begin(), room_.end());
    glBindVertexArray(stream_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, stream_vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(stream_.size() * sizeof(Vertex)),
                 stream_.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(stream_.size()));
  }

  // The static objects' shapes and the room, into the static buffer, with each object's
  // look and the context they were made in.
  void upload_static(const World& world, const FrameContext& context) {
    const auto& objects = world.objects();
    std::vector<Vertex> vertices;
    uploaded_.assign(objects.size(), UploadedLook());
    static_ranges_.assign(objects.size(), VertexRange());
    for (int i = 0; i < static_cast<int>(objects.size()); ++i) {
      if (objects[i].is_static) {
        const std::size_t first = vertices.size();
        add_drawn_object(&vertices, world, i, context);
        static_ranges_[i] = range_from(vertices, first);
        uploaded_[i] = UploadedLook(objects[i], context.hidden[i] != 0);
      }
    }
    const std::size_t first = vertices.size();
    vertices.insert(vertices.end(), room_.begin(), room_.end());
    room_range_ = range_from(vertices, first);
    glBindBuffer(GL_ARRAY_BUFFER, static_vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                 vertices.data(), GL_STATIC_DRAW);
    uploaded_context_ = context.key();
    static_stale_ = false;
  }

  // In the order of a whole-scene upload (objects by index, then the room), so equal-depth
  // ties resolve alike: static objects as uploaded from the static buffer, the others
  // tessellated into this frame's stream; what lies outside the view is left out.
  void draw_changes(const World& world, const FrameContext& context,
                    const std::array<double, 16>& clip) {
    if (static_stale_ || !same_key(context.key(), uploaded_context_)) {
      upload_static(world, context);
    }
    const auto& objects = world.objects();
    stream_.clear();
    DrawList draws;
    for (int i = 0; i < static_cast<int>(objects.size()); ++i) {
      if (i < static_cast<int>(uploaded_.size()) &&
          uploaded_[i].matches(objects[i], context.hidden[i] != 0)) {
        if (!outside_view(static_ranges_[i], clip)) {
          draws.add(false, static_ranges_[i]);
        }
        continue;
      }
      const std::size_t first = stream_.size();
      add_drawn_object(&stream_, world, i, context);
      const VertexRange range = range_from(stream_, first);
      if (outside_view(range, clip)) {
        stream_.resize(first);
      } else {
        draws.add(true, range);
      }
    }
    draws.add(false, room_range_);
    if (!stream_.empty()) {
      glBindBuffer(GL_ARRAY_BUFFER, stream_vbo_);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(stream_.size() * sizeof(Vertex)),
                   stream_.data(), GL_STREAM_DRAW);
    }
    for (const DrawList::Run& run : draws.runs) {
      glBindVertexArray(run.stream ? stream_vao_ : static_vao_);
      glMultiDrawArrays(GL_TRIANGLES, run.first.data(), run.count.data(),
                        static_cast<GLsizei>(run.first.size()));
    }
  }

  // Sets the view and projection of the agent's camera; returns their product.
  std::array<double, 16> set_camera(const AgentState& agent) {
    const Mat3 axes = agent.camera_axes();
    const Vec3 eye = agent.camera_position();
    // View: camera right, up, and backward (OpenGL looks down -z).
    float view[16];
    const Vec3 right = axes.col(0);
    const Vec3 up = axes.col(1);
    const Vec3 back = -axes.col(2);
    const Vec3 rows[3] = {right, up, back};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        view[c * 4 + r] = static_cast<float>(rows[r][c]);
      }
      view[12 + r] = static_cast<float>(-rows[r].dot(eye));
    }
    view[3] = view[7] = view[11] = 0.0f;
    view[15] = 1.0f;
    const double f = 1.0 / std::tan(kHorizontalFovDegrees / 2.0 * kDegToRad);
    const double aspect = static_cast<double>(width_) / height_;
    float projection[16] = {0};
    projection[0] = static_cast<float>(f / aspect);
    projection[5] = static_cast<float>(f);
    projection[10] = static_cast<float>((kFar + kNear) / (kNear - kFar));
    projection[11] = -1.0f;
    projection[14] = static_cast<float>(2.0 * kFar * kNear / (kNear - kFar));
    glUniformMatrix4fv(view_location_, 1, GL_FALSE, view);
    glUniformMatrix4fv(projection_location_, 1, GL_FALSE, projection);
    std::array<double, 16> clip{};
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        for (int k = 0; k < 4; ++k) {
          clip[c * 4 + r] += static_cast<double>(projection[k * 4 + r]) * view[c * 4 + k];
        }
      }
    }
    return clip;
  }

  // RGB, instances and depth of the frame just drawn.
  RenderedFrame read_frame() {
    RenderedFrame frame;
    frame.width = width_;
    frame.height = height_;
    const std::size_t n = static_cast<std::size_t>(width_) * height_;
    std::vector<std::uint8_t> rgba(n * 4);
    std::vector<std::int32_t> instance(n);
    std::vector<float> depth(n);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, width_, height_, GL_RED_INTEGER, GL_INT, instance.data());
    glReadBuffer(GL_COLOR_ATTACHMENT2);
    glReadPixels(0, 0, width_, height_, GL_RED, GL_FLOAT, depth.data());

    // OpenGL's rows run bottom-up; images run top-down.
    frame.rgb.width = width_;
    frame.rgb.height = height_;
    frame.rgb.channels = 3;
    frame.rgb.data.resize(n * 3);
    frame.depth.resize(n);
    frame.instance.resize(n);
    for (int y = 0; y < height_; ++y) {
      const std::size_t src = static_cast<std::size_t>(height_ - 1 - y) * width_;
      const std::size_t dst = static_cast<std::size_t>(y) * width_;
      for (int x = 0; x < width_; ++x) {
        for (int c = 0; c < 3; ++c) {
          frame.rgb.data[(dst + x) * 3 + c] = rgba[(src + x) * 4 + c];
        }
      }
      std::memcpy(&frame.depth[dst], &depth[src], width_ * sizeof(float));
      std::memcpy(&frame.instance[dst], &instance[src], width_ * sizeof(std::int32_t));
    }
    return frame;
  }

  // A vertex array over a new buffer of Vertex.
  static void make_vertex_array(GLuint* vao, GLuint* vbo) {
    glGenVertexArrays(1, vao);
    glBindVertexArray(*vao);
    glGenBuffers(1, vbo);
    glBindBuffer(GL_ARRAY_BUFFER, *vbo);
    // OpenGL takes attribute offsets as pointers.
    const auto offset = [](std::size_t bytes) {
      return reinterpret_cast<void*>(bytes);  // NOLINT(performance-no-int-to-ptr)
    };
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          offset(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          offset(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribIPointer(2, 1, GL_INT, sizeof(Vertex), offset(offsetof(Vertex, instance)));
    glEnableVertexAttribArray(3);
    glVertexAttribIPointer(3, 1, GL_INT, sizeof(Vertex), offset(offsetof(Vertex, cls)));
  }

  void setup_pipeline() {
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
      throw Error("renderer: shader program does not link");
    }
    glDeleteShader(vs);
    glDeleteShader(fs);
    view_location_ = glGetUniformLocation(program_, "view");
    projection_location_ = glGetUniformLocation(program_, "projection");

    make_vertex_array(&stream_vao_, &stream_vbo_);
    make_vertex_array(&static_vao_, &static_vbo_);

    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    GLuint targets[4];
    glGenRenderbuffers(4, targets);
    const GLenum formats[3] = {GL_RGBA8, GL_R32I, GL_R32F};
    for (int k = 0; k < 3; ++k) {
      glBindRenderbuffer(GL_RENDERBUFFER, targets[k]);
      glRenderbufferStorage(GL_RENDERBUFFER, formats[k], width_, height_);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + k, GL_RENDERBUFFER,
                                targets[k]);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, targets[3]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, targets[3]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw Error("renderer: the OpenGL framebuffer is incomplete");
    }
    const GLenum buffers[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(3, buffers);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DITHER);
    glDisable(GL_MULTISAMPLE);
  }

  int width_;
  int height_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string device_;
  GLuint program_ = 0;
  GLint view_location_ = -1;
  GLint projection_location_ = -1;
  GLuint stream_vao_ = 0;  // over stream_vbo_: each frame's changed objects
  GLuint stream_vbo_ = 0;
  GLuint static_vao_ = 0;  // over static_vbo_: the scene's static objects and the room
  GLuint static_vbo_ = 0;
  GLuint framebuffer_ = 0;
  std::vector<Vertex> room_;
  double floor_y_ = 0.0;
  SlabCuts cuts_;  // what the slabs are cut around (the navigable cells are the scene's)
  bool whole_scene_ = false;
  bool static_stale_ = true;                // set_scene since the static buffer's upload
  std::vector<UploadedLook> uploaded_;      // by object index
  std::vector<VertexRange> static_ranges_;  // by object index, in static_vbo_
  VertexRange room_range_;                  // in static_vbo_
  std::pair<std::vector<OrientedBox>, std::vector<int>> uploaded_context_;
  std::vector<Vertex> stream_;  // this frame's, kept for its capacity
};

}  // namespace

BinaryMask RenderedFrame::instance_mask(std::int32_t id) const {
  BinaryMask mask;
  mask.width = width;
  mask.height = height;
  mask.pixels.resize(instance.size());
  for (std::size_t i = 0; i < instance.size(); ++i) {
    mask.pixels[i] = instance[i] == id ? 1 : 0;
  }
  return mask;
}

std::unique_ptr<Renderer> Renderer::create(int width, int height) {
  return std::make_unique<GlRenderer>(width, height);
}

int select_object_by_mask(const World& world, const RenderedFrame& frame, const BinaryMask& mask) {
  // Overlap and area per instance.
  std::map<std::int32_t, std::array<long long, 2>> counts;  // id -> {overlap, area}
  long long mask_area = 0;
  for (std::size_t i = 0; i < frame.instance.size(); ++i) {
    const std::int32_t id = frame.instance[i];
    auto& c = counts[id];
    ++c[1];
    if (mask.pixels[i] != 0) {
      ++c[0];
      ++mask_area;
    }
  }
  struct Candidate {
    double iou;
    int index;
  };
  std::vector<Candidate> candidates;
  for (const auto& [id, c] : counts) {
    if (id <= 0 || c[0] == 0) {
      continue;
    }
    const int index = id - 1;
    const SimObject& o = world.objects()[index];
    if (index == world.held() || !o.flags.interactable()) {
      continue;
    }
    const double iou = static_cast<double>(c[0]) / static_cast<double>(c[1] + mask_area - c[0]);
    candidates.push_back({iou, index});
  }
  if (candidates.empty()) {
    return -1;
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.iou > b.iou; });
  return candidates.front().index;
}

std::vector<char> visible_in_frame(const World& world, const RenderedFrame& frame) {
  std::vector<char> visible(world.objects().size(), 0);
  const AgentState& agent = world.agent();
  const Mat3 axes = agent.camera_axes();  // right, up, forward
  const Vec3 eye = agent.camera_position();
  const double f = (frame.width / 2.0) / std::tan(kHorizontalFovDegrees / 2.0 * kDegToRad);
  const double limit = kVisibilityDistance * kVisibilityDistance;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * frame.width + u;
      const std::int32_t id = frame.instance[i];
      if (id <= 0 || visible[id - 1] != 0) {
        continue;
      }
      const double d = frame.depth[i];
      const Vec3 p = eye + axes.col(2) * d + axes.col(0) * ((u + 0.5 - frame.width / 2.0) / f * d) -
                     axes.col(1) * ((v + 0.5 - frame.height / 2.0) / f * d);
      const double dx = p.x() - agent.x;
      const double dz = p.z() - agent.z;
      if (dx * dx + dz * dz <= limit) {
        visible[id - 1] = 1;
      }
    }
  }
  return visible;
}

}  // namespace hlsm
