#include "hlsm/sim/assets/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <set>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include <nlohmann/json.hpp>

#include "hlsm/core/assignment.h"
#include "hlsm/core/error.h"
#include "hlsm/core/frames.h"
#include "hlsm/core/object_id.h"
#include "hlsm/core/paths.h"
#include "hlsm/sim/assets/navigability.h"
#include "hlsm/sim/scene/receptacle_rules.h"
#include "hlsm/sim/world/episode_setup.h"

namespace hlsm {

using nlohmann::json;

namespace {

constexpr double kGrid = 0.25;
// The agent's y above the floor in AI2-THOR (the capsule's centre).
constexpr double kAgentHeightAboveFloor = 0.9009992;
// How far (horizontally) a renamed metadata object may stand from the id it stands for,
// and the kinds of furniture whose types AI2-THOR exchanged after 2.1.0 (as the metadata
// shows: one of a kind standing where ALFRED's id of another kind is).
constexpr double kRenamedReach = 0.1;
constexpr std::array<std::array<std::string_view, 7>, 3> kRenamedKinds = {{
    {"DiningTable", "CoffeeTable", "SideTable", "Desk", "Dresser", "Shelf", "Cart"},
    {"Cabinet", "Drawer"},
    {"Bathtub", "BathtubBasin"},
}};

bool same_kind(std::string_view a, std::string_view b) {
  return std::any_of(kRenamedKinds.begin(), kRenamedKinds.end(), [&](const auto& kind) {
    return std::find(kind.begin(), kind.end(), a) != kind.end() &&
           std::find(kind.begin(), kind.end(), b) != kind.end();
  });
}

int to_cell(double metres) {
  return static_cast<int>(std::lround(metres / kGrid));
}

Vec3 vec_field(const json& j, const std::string& key, const std::string& file,
               const std::string& path) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_object()) {
    throw DataError(file, path + "." + key, "missing or not an {x, y, z} object");
  }
  try {
    return {it->at("x").get<double>(), it->at("y").get<double>(), it->at("z").get<double>()};
  } catch (const json::exception& e) {
    throw DataError(file, path + "." + key, std::string("bad vector: ") + e.what());
  }
}

bool flag_field(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_boolean() && it->get<bool>();
}

// Grid cells are keyed as one integer for hashing.
long long cell_key(int x, int z) {
  return (static_cast<long long>(x) << 32) ^ (z & 0xffffffffLL);
}

}  // namespace

std::vector<MetadataObject> load_object_metadata(const std::filesystem::path& path) {
  const std::string file = path.string();
  json root;
  try {
    root = json::parse(read_file(path));
  } catch (const json::parse_error& e) {
    throw DataError(file, "", std::string("malformed JSON (") + e.what() + ")");
  }
  if (!root.is_object()) {
    throw DataError(file, "", "expected an object keyed by objectId");
  }
  std::vector<MetadataObject> objects;
  for (const auto& [id, o] : root.items()) {
    const std::string p = id;
    MetadataObject m;
    m.object_id = id;
    if (!o.contains("objectType") || !o["objectType"].is_string()) {
      throw DataError(file, p + ".objectType", "missing or not a string");
    }
    m.object_type = o["objectType"].get<std::string>();
    m.asset_id = o.value("assetId", std::string());
    m.position = vec_field(o, "position", file, p);
    m.rotation = vec_field(o, "rotation", file, p);
    const auto obb = o.find("objectOrientedBoundingBox");
    if (obb != o.end() && obb->is_object() && obb->contains("cornerPoints")) {
      const json& corners = (*obb)["cornerPoints"];
      if (!corners.is_array() || corners.size() != 8) {
        throw DataError(file, p + ".objectOrientedBoundingBox.cornerPoints", "expected 8 points");
      }
      std::array<Vec3, 8> c;
      for (int i = 0; i < 8; ++i) {
        c[i] = {corners[i][0].get<double>(), corners[i][1].get<double>(),
                corners[i][2].get<double>()};
      }
      m.box = OrientedBox::from_corners(c);
    } else {
      const auto aabb = o.find("axisAlignedBoundingBox");
      if (aabb == o.end() || !aabb->is_object()) {
        throw DataError(file, p + ".axisAlignedBoundingBox", "missing (and no oriented box)");
      }
      m.box = OrientedBox::axis_aligned(
          vec_field(*aabb, "center", file, p + ".axisAlignedBoundingBox"),
          vec_field(*aabb, "size", file, p + ".axisAlignedBoundingBox") / 2.0);
    }
    m.flags.pickupable = flag_field(o, "pickupable");
    m.flags.receptacle = flag_field(o, "receptacle");
    m.flags.openable = flag_field(o, "openable");
    m.flags.toggleable = flag_field(o, "toggleable");
    m.flags.sliceable = flag_field(o, "sliceable");
    m.is_open = flag_field(o, "isOpen");
    m.is_toggled = flag_field(o, "isToggled");
    objects.push_back(std::move(m));
  }
  // Deterministic order regardless of the JSON library's map order.
  std::sort(objects.begin(), objects.end(), [](const MetadataObject& a, const MetadataObject& b) {
    return a.object_id < b.object_id;
  });
  return objects;
}

std::map<std::string, Vec3> load_type_sizes(const std::filesystem::path& asset_database) {
  const std::string file = asset_database.string();
  json root;
  try {
    root = json::parse(read_file(asset_database));
  } catch (const json::parse_error& e) {
    throw DataError(file, "", std::string("malformed JSON (") + e.what() + ")");
  }
  std::map<std::string, Vec3> sizes;
  for (const auto& [type, assets] : root.items()) {
    std::vector<double> xs;
    std::vector<double> ys;
    std::vector<double> zs;
    for (const auto& a : assets) {
      const auto bb = a.find("boundingBox");
      if (bb == a.end()) {
        continue;
      }
      xs.push_back(bb->value("x", 0.0));
      ys.push_back(bb->value("y", 0.0));
      zs.push_back(bb->value("z", 0.0));
    }
    if (xs.empty()) {
      continue;
    }
    auto median = [](std::vector<double>& v) {
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    };
    sizes[type] = Vec3(median(xs), median(ys), median(zs)) / 2.0;
  }
  return sizes;
}

std::vector<std::array<int, 2>> expert_cells(const Trajectory& t) {
  const InitAction& init = t.scene.init_action;
  int x = to_cell(init.x);
  int z = to_cell(init.z);
  int rotation = ((init.rotation % 360) + 360) % 360;
  std::vector<std::array<int, 2>> cells = {{x, z}};
  for (const LowAction& a : t.low_actions) {
    const std::string& action = a.api_action.action;
    if (action == "MoveAhead") {
      const auto step = grid_forward(rotation);
      x += step[0];
      z += step[1];
      cells.push_back({x, z});
    } else if (action == "RotateRight") {
      rotation = (rotation + 90) % 360;
    } else if (action == "RotateLeft") {
      rotation = (rotation + 270) % 360;
    }
  }
  return cells;
}

namespace {

struct Reference {
  std::string id;
  std::string type;  // the object's own type (SinkBasin for basins)
  Vec3 position;
};

// Static objectIds ALFRED's trajectories and openable poses name, excluding movables.
std::vector<Reference> static_references(const SceneSources& s,
                                         const std::set<std::string>& movable_types) {
  std::set<std::string> ids;
  auto add = [&](const std::string& id) {
    if (!id.empty()) {
      ids.insert(id);
    }
  };
  for (const Trajectory* t : s.trajectories) {
    for (const HighPddl& h : t->high_pddl) {
      add(h.planner_action.object_id);
      add(h.planner_action.receptacle_object_id);
    }
    for (const LowAction& a : t->low_actions) {
      add(a.api_action.object_id);
      add(a.api_action.receptacle_object_id);
    }
  }
  for (const auto& [id, pose] : s.layout.openable) {
    add(id);
  }
  std::vector<Reference> refs;
  for (const std::string& text : ids) {
    const ObjectId id = parse_object_id(text);
    if (id.is_slice() || movable_types.count(id.type) > 0) {
      continue;
    }
    refs.push_back({text, id.object_type(), Vec3(id.x, id.y, id.z)});
  }
  return refs;
}

Vec3 id_position(const std::string& id) {
  const auto parsed = try_parse_object_id(id);
  return parsed ? Vec3(parsed->x, parsed->y, parsed->z) : Vec3::Zero();
}

// Where ALFRED's id puts an object relative to the metadata's, horizontally only: rooms
// were re-laid out after 2.1.0, but a height difference is a changed pivot (a faucet's
// pivot moved 0.23 m while its mesh stayed), not a moved object.
Vec3 horizontal_offset(const Vec3& alfred, const Vec3& metadata) {
  return {alfred.x() - metadata.x(), 0.0, alfred.z() - metadata.z()};
}

// How many navigable cells lie within kFrontReach in front of a box's face (`axis`, a
// horizontal box axis times its sign), across the face's width.
constexpr double kFrontReach = 1.0;
int free_cells_in_front(const OrientedBox& box, int k, double sign,
                        const std::vector<std::array<int, 2>>& navigable) {
  const int other = 2 - k;
  int n = 0;
  for (const auto& c : navigable) {
    const Vec3 local = box.to_local(Vec3(c[0] * kGrid, box.center.y(), c[1] * kGrid));
    const double out = sign * local[k] - box.half_extents[k];
    if (out > 0.0 && out <= kFrontReach &&
        std::abs(local[other]) <= box.half_extents[other] + kGrid / 2) {
      ++n;
    }
  }
  return n;
}

// The horizontal local axis of `box` whose face the line from its centre towards `toward`
// (where the agent opens it) leaves through: a wide, shallow drawer faces the side it is
// shallow on even when the agent stands off to its end. Where that face has no free floor
// in front of it and another has, the one of those the line leaves through most nearly.
Vec3 facing_axis(const OrientedBox& box, const Vec3& toward,
                 const std::vector<std::array<int, 2>>& navigable) {
  Vec3 d = toward - box.center;
  d.y() = 0.0;
  struct Face {
    Vec3 axis;
    double score;
    int free;
  };
  std::vector<Face> faces;
  for (int k : {0, 2}) {
    for (double sign : {1.0, -1.0}) {
      Vec3 axis = sign * box.axes.col(k);
      axis.y() = 0.0;
      if (axis.norm() < 1e-6) {
        continue;
      }
      axis.normalize();
      faces.push_back({axis, axis.dot(d) / std::max(box.half_extents[k], 1e-3),
                       free_cells_in_front(box, k, sign, navigable)});
    }
  }
  if (faces.empty()) {
    return Vec3::Zero();
  }
  const auto by_score = [](const Face& a, const Face& b) { return a.score < b.score; };
  const Face best = *std::max_element(faces.begin(), faces.end(), by_score);
  if (best.free > 0) {
    return best.axis;
  }
  std::vector<Face> open;
  std::copy_if(faces.begin(), faces.end(), std::back_inserter(open),
               [](const Face& f) { return f.free > 0; });
  return open.empty() ? best.axis : std::max_element(open.begin(), open.end(), by_score)->axis;
}

constexpr double kWallSetback = 0.1;

constexpr double kFootprintReach = 0.3;

// Windows and paintings hang on a wall, yet the metadata gives a corner window one box
// over both its walls, which fills the room's corner. Such a box is flattened to a panel
// against the face its id stands at.
constexpr double kMaxWallDepth = 0.15;  // half extents
constexpr double kWallPanel = 0.025;

void flatten_against_wall(StaticObject* o) {
  OrientedBox& b = o->box;
  if ((o->object_type != "Window" && o->object_type != "Painting") ||
      std::min(b.half_extents.x(), b.half_extents.z()) <= kMaxWallDepth) {
    return;
  }
  const Vec3 id = b.to_local(id_position(o->object_id));
  const int k =
      std::fabs(id.x()) / b.half_extents.x() >= std::fabs(id.z()) / b.half_extents.z() ? 0 : 2;
  const double side = id[k] >= 0.0 ? 1.0 : -1.0;
  b.center += b.axes.col(k) * side * (b.half_extents[k] - kWallPanel);
  b.half_extents[k] = kWallPanel;
}

// A shelf's metadata box is its board and the space above it, up to the next board: the
// pivot (the id's height) sits at the box's bottom, where what stands on the shelf stands
// and where ALFRED's masks of the shelf are. Drawn at the box's top, the board hung up to
// 0.3 m too high, among what stands on the shelf below. Such a box becomes the board under
// it, its top at the box's bottom (also where the pivot is a few centimetres up: what
// stands on the shelf lies at the box's bottom, not at the pivot).
// A pivot away from the box (a shelf matched to another object's box) leaves it alone.
constexpr double kShelfBoard = 0.02;  // thickness
constexpr double kPivotSlack = 0.03;  // how far outside the box the pivot may lie

void shelf_board(StaticObject* o) {
  OrientedBox& b = o->box;
  if (o->object_type != "Shelf" || !b.upright()) {
    return;
  }
  const double pivot = id_position(o->object_id).y();
  if (pivot < b.min_y() - kPivotSlack || pivot > b.max_y() + kPivotSlack) {
    return;
  }
  b.center.y() = b.min_y() - kShelfBoard / 2.0;
  b.half_extents.y() = kShelfBoard / 2.0;
}

// A basin's metadata box may reach far beyond its sink or bathtub (one reaches from the
// world's origin across the room). A basin box that reaches more than kMaxBasinOverhang
// past its sink's or bathtub's is cut to that box.
constexpr double kMaxBasinOverhang = 0.5;

void clip_basins(std::vector<StaticObject>* objects) {
  for (StaticObject& basin : *objects) {
    if (!is_basin_type(basin.object_type) || !basin.box.axes.isIdentity(1e-9)) {
      continue;
    }
    const std::string parent_id = basin.object_id.substr(0, basin.object_id.rfind('|'));
    const auto parent = std::find_if(objects->begin(), objects->end(), [&](const StaticObject& o) {
      return o.object_id == parent_id;
    });
    if (parent == objects->end()) {
      continue;
    }
    const auto in = basin.box.bounds();
    const auto out = parent->box.bounds();
    double overhang = 0.0;
    for (int k : {0, 2}) {
      overhang = std::max({overhang, out[0][k] - in[0][k], in[1][k] - out[1][k]});
    }
    if (overhang > kMaxBasinOverhang) {
      const Vec3 lo = in[0].cwiseMax(out[0]);
      const Vec3 hi = in[1].cwiseMin(out[1]);
      basin.box = OrientedBox::axis_aligned((lo + hi) / 2.0, (hi - lo) / 2.0);
    }
  }
}

// A cabinet or drawer under a sink stops below its basin, whose box it may reach up into
// (over what lies in the basin). It stops kBelowBasin under the basin's bottom, so the two
// faces do not fight over the pixels.
constexpr double kBelowBasin = 0.01;

void clear_basins(std::vector<StaticObject>* objects) {
  for (const StaticObject& basin : *objects) {
    if (!is_basin_type(basin.object_type)) {
      continue;
    }
    const auto in = basin.box.bounds();
    for (StaticObject& o : *objects) {
      OrientedBox& b = o.box;
      if ((o.object_type != "Cabinet" && o.object_type != "Drawer") || !b.upright()) {
        continue;
      }
      const auto at = b.bounds();
      const bool under = footprints_overlap(b, basin.box);
      const double top = at[1].y();
      const double bottom = in[0].y() - kBelowBasin;
      if (under && top > bottom && top < in[1].y() && at[0].y() < bottom) {
        b.center.y() = (at[0].y() + bottom) / 2.0;
        b.half_extents.y() = (bottom - at[0].y()) / 2.0;
      }
    }
  }
}

// A loft bed's box reaches down to the floor over the furniture standing under it, hiding
// it and what stands on it. A bed box with furniture standing under it (centred in its
// footprint, from the floor up to kLoftClearance below the bed's top) starts above the
// tallest of them.
constexpr double kLoftClearance = 0.3;

void raise_lofts(std::vector<StaticObject>* objects) {
  for (StaticObject& bed : *objects) {
    OrientedBox& b = bed.box;
    if (bed.object_type != "Bed" || !b.upright()) {
      continue;
    }
    const auto at = b.bounds();
    double floor = at[0].y();
    for (const StaticObject& o : *objects) {
      if (&o == &bed || o.object_type == "Floor" || o.object_type == "Bed") {
        continue;
      }
      const auto under = o.box.bounds();
      const Vec3 local = b.to_local(o.box.center);
      if (std::fabs(local.x()) < b.half_extents.x() && std::fabs(local.z()) < b.half_extents.z() &&
          under[0].y() < at[0].y() + kLoftClearance && under[1].y() < at[1].y() - kLoftClearance) {
        floor = std::max(floor, under[1].y());
      }
    }
    if (floor > at[0].y()) {
      b.center.y() = (floor + at[1].y()) / 2.0;
      b.half_extents.y() = (at[1].y() - floor) / 2.0;
    }
  }
}

// The edge a door turns on, along its front. Its pivot, the position its id gives, is its
// hinge where it lies out at one side of the box (at least kHingeSide of the half width
// from the centre; else paired doors open over their neighbours). Else the agent stands
// clear of the door's swing: the hinge is on the side of the front away from `toward`,
// where it stands to open it (left of the front, seen from outside, if it stands centred).
constexpr double kHingeSide = 0.5;

Vec3 door_hinge(const StaticObject& o, const Vec3& toward) {
  const Vec3 across = Vec3::UnitY().cross(o.front).normalized();  // left, seen from outside
  if (const auto id = try_parse_object_id(o.object_id); id && !o.front.isZero()) {
    const double width = o.box.half_extent_along(across);
    const double side = (Vec3(id->x, o.box.center.y(), id->z) - o.box.center).dot(across);
    if (std::abs(side) >= kHingeSide * width) {
      return side > 0.0 ? across : Vec3(-across);
    }
  }
  const double offset = (toward - o.box.center).dot(across);
  return offset > 0.05 ? Vec3(-across) : across;
}

// A desk's box takes in its hutch, a TV stand's its lower shelf: what starts inside such a
// surface's box well below its top, and in no other object there (a drawer, a shelf),
// rests on a lower surface. Where the bottoms of kMinLevelPoses distinct starts of the
// scene's trajectories lie within kLevelSpread of each other, at least kMinBelowTop below
// the top, a surface level lies kLevelGap under the lowest of them. `starts` are the
// starts' pivots with the height of their box's bottom.
constexpr int kMinLevelPoses = 10;
constexpr double kMinBelowTop = 0.15;
constexpr double kLevelSpread = 0.05;
// The level lies this far below the lowest bottom: the calibration moves the movables'
// boxes by a few millimetres, and a thin pencil must not sink into the slab.
constexpr double kLevelGap = 0.01;

void find_surface_levels(std::vector<StaticObject>* objects, const std::vector<Vec3>& starts) {
  for (StaticObject& o : *objects) {
    if (!is_surface_type(o.object_type) || o.object_type == "Shelf" || !o.box.upright()) {
      continue;
    }
    std::vector<double> heights;
    for (const Vec3& p : starts) {
      const Vec3 local = o.box.to_local(p);
      if (std::abs(local.x()) > o.box.half_extents.x() ||
          std::abs(local.z()) > o.box.half_extents.z() || p.y() < o.box.min_y() + 0.05 ||
          p.y() > o.box.max_y() - kMinBelowTop) {
        continue;
      }
      const bool in_other =
          std::any_of(objects->begin(), objects->end(),
                      [&](const StaticObject& q) { return &q != &o && q.box.contains(p, 0.02); });
      if (!in_other) {
        heights.push_back(p.y());
      }
    }
    std::sort(heights.begin(), heights.end());
    for (std::size_t i = 0; i < heights.size();) {
      std::size_t j = i;
      while (j < heights.size() && heights[j] - heights[i] <= kLevelSpread) {
        ++j;
      }
      if (static_cast<int>(j - i) >= kMinLevelPoses) {
        o.surface_levels.push_back(heights[i] - kLevelGap);
      }
      i = j;
    }
  }
}

// Grid cells of the room, with their bounding rectangle.
struct RoomCells {
  std::unordered_set<long long> cells;
  int min_x = 1 << 30;
  int min_z = 1 << 30;
  int max_x = -(1 << 30);
  int max_z = -(1 << 30);

  void mark(int x, int z) {
    cells.insert(cell_key(x, z));
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_z = std::min(min_z, z);
    max_z = std::max(max_z, z);
  }
};

// Inside: navigable cells, every cell within kFootprintReach of an object's footprint
// (counters hang over cabinets, shelves over counters: the walls stand behind all of them,
// and a fridge may stand beyond the last free cell) and every cell near where a movable
// object starts in one of train's trajectories of the scene.
RoomCells room_cells(const SceneAsset& asset, const std::vector<Vec3>& movable_positions) {
  RoomCells room;
  for (const auto& c : asset.navigable) {
    room.mark(c[0], c[1]);
  }
  const auto near = [](const Vec3& a, const Vec3& b) {
    return std::fabs(a.x() - b.x()) <= kGrid / 2 + kFootprintReach &&
           std::fabs(a.z() - b.z()) <= kGrid / 2 + kFootprintReach;
  };
  for (const StaticObject& o : asset.objects) {
    const auto b = o.box.bounds();
    if (o.object_type == "Floor") {
      continue;
    }
    for (int x = to_cell(b[0].x()) - 1; x <= to_cell(b[1].x()) + 1; ++x) {
      for (int z = to_cell(b[0].z()) - 1; z <= to_cell(b[1].z()) + 1; ++z) {
        const Vec3 centre(x * kGrid, o.box.center.y(), z * kGrid);
        if (near(o.box.closest_point(centre), centre)) {
          room.mark(x, z);
        }
      }
    }
  }
  const int reach = static_cast<int>(std::ceil((kGrid / 2 + kFootprintReach) / kGrid));
  for (const Vec3& p : movable_positions) {
    for (int x = to_cell(p.x()) - reach; x <= to_cell(p.x()) + reach; ++x) {
      for (int z = to_cell(p.z()) - reach; z <= to_cell(p.z()) + reach; ++z) {
        if (near(p, Vec3(x * kGrid, p.y(), z * kGrid))) {
          room.mark(x, z);
        }
      }
    }
  }
  return room;
}

// The cells of the room's bounding rectangle, grown by one, that a flood fill from its
// corner reaches without entering the room.
std::unordered_set<long long> outside_cells(const RoomCells& room) {
  std::unordered_set<long long> outside;
  std::queue<std::array<int, 2>> frontier;
  frontier.push({room.min_x - 1, room.min_z - 1});
  outside.insert(cell_key(room.min_x - 1, room.min_z - 1));
  while (!frontier.empty()) {
    const auto [x, z] = frontier.front();
    frontier.pop();
    const int dx[4] = {1, -1, 0, 0};
    const int dz[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx[k];
      const int nz = z + dz[k];
      if (nx < room.min_x - 1 || nx > room.max_x + 1 || nz < room.min_z - 1 ||
          nz > room.max_z + 1) {
        continue;
      }
      const long long key = cell_key(nx, nz);
      if (room.cells.count(key) > 0 || outside.count(key) > 0) {
        continue;
      }
      outside.insert(key);
      frontier.push({nx, nz});
    }
  }
  return outside;
}

void compute_walls(const SceneAsset& asset, const std::vector<Vec3>& movable_positions,
                   std::vector<WallSegment>* walls) {
  const RoomCells room = room_cells(asset, movable_positions);
  if (room.cells.empty()) {
    return;
  }
  const std::unordered_set<long long> outside = outside_cells(room);
  // A wall runs along each edge between a room cell and an outside cell, set back by
  // kWallSetback: the agent's body keeps its centre about 0.2 m from real walls, and what
  // leans against them (a bat, a mop) stands in that strip. Segments are lengthened by the
  // same amount so that corners stay closed.
  const double h = kGrid / 2.0;
  const double m = kWallSetback;
  for (int x = room.min_x - 1; x <= room.max_x + 1; ++x) {
    for (int z = room.min_z - 1; z <= room.max_z + 1; ++z) {
      if (outside.count(cell_key(x, z)) > 0) {
        continue;
      }
      const double cx = x * kGrid;
      const double cz = z * kGrid;
      if (outside.count(cell_key(x + 1, z)) > 0) {
        walls->push_back({cx + h + m, cz - h - m, cx + h + m, cz + h + m});
      }
      if (outside.count(cell_key(x - 1, z)) > 0) {
        walls->push_back({cx - h - m, cz - h - m, cx - h - m, cz + h + m});
      }
      if (outside.count(cell_key(x, z + 1)) > 0) {
        walls->push_back({cx - h - m, cz + h + m, cx + h + m, cz + h + m});
      }
      if (outside.count(cell_key(x, z - 1)) > 0) {
        walls->push_back({cx - h - m, cz - h - m, cx + h + m, cz - h - m});
      }
    }
  }
}

// The movable reference a metadata object gives: only its yaw is undone, since its tilts
// encode how the newer asset's mesh is modelled (a 5.0 butter knife lies flat at z = 90,
// a 2.1 one at z = 0), so the box keeps the reference's resting shape and turns with the pose.
MovableReference movable_reference(const MetadataObject& m) {
  MovableReference r;
  r.object_type = m.object_type;
  r.position = m.position;
  const Mat3 rotation = yaw_rotation(m.rotation.y());
  r.half_extents = m.box.half_extents;
  r.pivot_to_center = rotation.transpose() * (m.box.center - m.position);
  r.local_axes = rotation.transpose() * m.box.axes;
  r.flags = m.flags;
  r.is_open = m.is_open;
  r.is_toggled = m.is_toggled;
  return r;
}

// Per type, the assignment of least total distance between the references and the
// statics not yet tied.
void match_by_type(const std::vector<Reference>& refs,
                   const std::vector<const MetadataObject*>& statics, std::vector<int>* ref_match,
                   std::vector<int>* assigned_ref) {
  std::set<std::string> types;
  for (const Reference& r : refs) {
    types.insert(r.type);
  }
  for (const std::string& type : types) {
    std::vector<int> rows;
    std::vector<int> cols;
    for (std::size_t r = 0; r < refs.size(); ++r) {
      if ((*ref_match)[r] < 0 && refs[r].type == type) {
        rows.push_back(static_cast<int>(r));
      }
    }
    for (std::size_t i = 0; i < statics.size(); ++i) {
      if ((*assigned_ref)[i] < 0 && statics[i]->object_type == type) {
        cols.push_back(static_cast<int>(i));
      }
    }
    if (rows.empty() || cols.empty()) {
      continue;
    }
    std::vector<std::vector<double>> cost(rows.size(), std::vector<double>(cols.size()));
    for (std::size_t a = 0; a < rows.size(); ++a) {
      for (std::size_t b = 0; b < cols.size(); ++b) {
        cost[a][b] = (id_position(statics[cols[b]]->object_id) - refs[rows[a]].position).norm();
      }
    }
    const std::vector<int> chosen = min_cost_assignment(cost);
    for (std::size_t a = 0; a < rows.size(); ++a) {
      if (chosen[a] >= 0) {
        (*ref_match)[rows[a]] = cols[chosen[a]];
        (*assigned_ref)[cols[chosen[a]]] = rows[a];
      }
    }
  }
}

// Ids left over: an unreferenced metadata object of another type of the same kind standing
// within kRenamedReach of the id's place.
void match_renamed(const std::vector<Reference>& refs,
                   const std::vector<const MetadataObject*>& statics, std::vector<int>* ref_match,
                   std::vector<int>* assigned_ref) {
  for (std::size_t r = 0; r < refs.size(); ++r) {
    if ((*ref_match)[r] >= 0) {
      continue;
    }
    int nearest = -1;
    double best = kRenamedReach;
    for (std::size_t i = 0; i < statics.size(); ++i) {
      const double d =
          horizontal_offset(refs[r].position, id_position(statics[i]->object_id)).norm();
      if ((*assigned_ref)[i] < 0 && d <= best && same_kind(refs[r].type, statics[i]->object_type)) {
        best = d;
        nearest = static_cast<int>(i);
      }
    }
    if (nearest >= 0) {
      (*ref_match)[r] = nearest;
      (*assigned_ref)[nearest] = static_cast<int>(r);
    }
  }
}

// For each reference, the index of the static it is tied to (-1: none): exact ids first,
// then, per type, the assignment of least total distance (greedy nearest pairs mismatch a
// re-laid-out dresser's rows when its pivots moved), then an unreferenced object of another
// type of the same kind at the id's place (the same furniture under its newer name).
std::vector<int> match_references(const std::vector<Reference>& refs,
                                  const std::vector<const MetadataObject*>& statics) {
  std::vector<int> assigned_ref(statics.size(), -1);
  std::vector<int> ref_match(refs.size(), -1);
  std::unordered_map<std::string, int> static_by_id;
  for (std::size_t i = 0; i < statics.size(); ++i) {
    static_by_id[statics[i]->object_id] = static_cast<int>(i);
  }
  for (std::size_t r = 0; r < refs.size(); ++r) {
    const auto it = static_by_id.find(refs[r].id);
    if (it != static_by_id.end() && statics[it->second]->object_type == refs[r].type) {
      ref_match[r] = it->second;
      assigned_ref[it->second] = static_cast<int>(r);
    }
  }
  match_by_type(refs, statics, &ref_match, &assigned_ref);
  match_renamed(refs, statics, &ref_match, &assigned_ref);
  return ref_match;
}

StaticObject static_object(const MetadataObject& m) {
  StaticObject o;
  o.object_id = m.object_id;
  o.object_type = m.object_type;
  o.source_id = m.object_id;
  o.box = m.box;
  o.flags = m.flags;
  o.is_open = m.is_open;
  o.is_toggled = m.is_toggled;
  return o;
}

// A metadata object tied to ALFRED's id takes the id and its type, moved to where the id
// puts it. A drawer's id is its box's centre in 2.1 but not its pivot in the re-laid-out
// 5.0 dressers: drawers move by their centres.
void take_reference(const Reference& ref, StaticObject* o) {
  if (ref.id == o->object_id) {
    o->match = IdMatch::kExact;
    return;
  }
  o->match = ref.type == o->object_type ? IdMatch::kNearest : IdMatch::kRenamed;
  o->object_type = ref.type;
  const Vec3 from = o->object_type == "Drawer" ? o->box.center : id_position(o->object_id);
  o->box = o->box.translated(horizontal_offset(ref.position, from));
  o->object_id = ref.id;
}

// An id the metadata cannot supply: the shape of the nearest object of the type, or the
// type's typical size from the asset database, placed at the id.
StaticObject synthesized_object(const Reference& ref,
                                const std::vector<const MetadataObject*>& statics,
                                const std::map<std::string, Vec3>* type_sizes) {
  StaticObject o;
  o.object_id = ref.id;
  o.object_type = ref.type;
  o.match = IdMatch::kSynthesized;
  const MetadataObject* nearest = nullptr;
  double best = 1e30;
  for (const MetadataObject* m : statics) {
    const double d = (m->position - ref.position).norm();
    if (m->object_type == ref.type && d < best) {
      best = d;
      nearest = m;
    }
  }
  if (nearest != nullptr) {
    o.box =
        nearest->box.translated(horizontal_offset(ref.position, id_position(nearest->object_id)));
    o.flags = nearest->flags;
    o.source_id = nearest->object_id;
    return o;
  }
  Vec3 half(0.25, 0.25, 0.25);
  if (type_sizes != nullptr) {
    if (const auto it = type_sizes->find(ref.type); it != type_sizes->end()) {
      half = it->second;
    }
  }
  o.box = OrientedBox::axis_aligned(ref.position, half);
  // Types ALFRED interacts with are receptacles, openables or toggles; Put, Open and
  // Toggle check the flags, so grant what the expert uses the object for.
  o.flags.receptacle = true;
  return o;
}

// Synthesized objects without a template, and renamed ones, get their affordances from
// how train's experts use them.
void grant_used_affordances(const std::vector<const Trajectory*>& trajectories,
                            std::vector<StaticObject>* objects) {
  for (StaticObject& o : *objects) {
    if ((o.match != IdMatch::kSynthesized || !o.source_id.empty()) &&
        o.match != IdMatch::kRenamed) {
      continue;
    }
    for (const Trajectory* t : trajectories) {
      for (const LowAction& a : t->low_actions) {
        if (a.api_action.receptacle_object_id == o.object_id) {
          o.flags.receptacle = true;
        }
        if (a.api_action.object_id != o.object_id) {
          continue;
        }
        const std::string& action = a.api_action.action;
        if (action == "OpenObject" || action == "CloseObject") {
          o.flags.openable = true;
        } else if (action == "ToggleObjectOn" || action == "ToggleObjectOff") {
          o.flags.toggleable = true;
        }
      }
    }
  }
}

// The floor's top, else the lowest start less the agent's height above the floor.
double floor_height(const std::vector<StaticObject>& objects,
                    const std::vector<const Trajectory*>& trajectories) {
  double floor_y = 1e30;
  for (const StaticObject& o : objects) {
    if (o.object_type == "Floor") {
      floor_y = std::min(floor_y, o.box.max_y());
    }
  }
  if (floor_y > 1e29) {
    floor_y = 0.0;
    for (const Trajectory* t : trajectories) {
      floor_y = std::min(floor_y, t->scene.init_action.y - kAgentHeightAboveFloor);
    }
  }
  return floor_y;
}

// Layout cells, the cells beside them the agent's footprint fits on, and the cells train's
// experts stand on.
std::vector<std::array<int, 2>> navigable_cells(const SceneSources& s) {
  std::set<std::array<int, 2>> layout;
  for (const auto& p : s.layout.reachable) {
    layout.insert({to_cell(p[0]), to_cell(p[1])});
  }
  std::set<std::array<int, 2>> cells = geometric_cells(s.metadata, layout);
  cells.insert(layout.begin(), layout.end());
  for (const Trajectory* t : s.trajectories) {
    for (const auto& c : expert_cells(*t)) {
      cells.insert(c);
    }
  }
  return {cells.begin(), cells.end()};
}

// Fronts and hinges of openables, and of coffee machines (drawn open at the front, where
// the mug stands), facing where the layout says an agent opens them, else the nearest
// navigable cell.
void set_fronts(const Layout& layout, SceneAsset* asset) {
  for (StaticObject& o : asset->objects) {
    if (!o.flags.openable && o.object_type != "CoffeeMachine") {
      continue;
    }
    const auto pose = layout.openable.find(o.object_id);
    Vec3 toward = o.box.center;
    if (pose != layout.openable.end()) {
      toward = Vec3(pose->second.x, o.box.center.y(), pose->second.z);
    } else {
      double best = 1e30;
      for (const auto& c : asset->navigable) {
        const Vec3 p(c[0] * kGrid, o.box.center.y(), c[1] * kGrid);
        const double d = (p - o.box.center).squaredNorm();
        if (d < best) {
          best = d;
          toward = p;
        }
      }
    }
    o.front = facing_axis(o.box, toward, asset->navigable);
    o.hinge = door_hinge(o, toward);
  }
}

// Where train's trajectories of the scene start their movable objects (distinct
// positions), and the bottoms of their boxes there (the shape of the nearest metadata
// object of the type).
struct MovableStarts {
  std::vector<Vec3> positions;
  std::vector<Vec3> bottoms;
};

MovableStarts movable_starts(const SceneAsset& asset,
                             const std::vector<const Trajectory*>& trajectories) {
  MovableStarts starts;
  std::set<std::array<long long, 3>> seen;
  for (const Trajectory* t : trajectories) {
    for (const ObjectPose& p : t->scene.object_poses) {
      const std::array<long long, 3> key = {std::llround(p.position.x * 1000.0),
                                            std::llround(p.position.y * 1000.0),
                                            std::llround(p.position.z * 1000.0)};
      if (!seen.insert(key).second) {
        continue;
      }
      const Vec3 at(p.position.x, p.position.y, p.position.z);
      starts.positions.push_back(at);
      if (const MovableReference* ref = nearest_movable(asset, p.object_type(), at)) {
        const Mat3 rotation = euler_rotation(Vec3(p.rotation.x, p.rotation.y, p.rotation.z));
        starts.bottoms.emplace_back(at.x(), posed_box(*ref, at, rotation).min_y(), at.z());
      }
    }
  }
  return starts;
}

// The static objects: the metadata's, tied to ALFRED's ids, then those only ALFRED's ids name.
void add_static_objects(const SceneSources& s, const std::set<std::string>& movable_types,
                        const std::vector<const MetadataObject*>& statics, SceneAsset* asset) {
  const std::vector<Reference> refs = static_references(s, movable_types);
  const std::vector<int> ref_match = match_references(refs, statics);
  std::vector<int> assigned_ref(statics.size(), -1);
  for (std::size_t r = 0; r < refs.size(); ++r) {
    if (ref_match[r] >= 0) {
      assigned_ref[ref_match[r]] = static_cast<int>(r);
    }
  }
  for (std::size_t i = 0; i < statics.size(); ++i) {
    StaticObject o = static_object(*statics[i]);
    if (assigned_ref[i] >= 0) {
      take_reference(refs[assigned_ref[i]], &o);
    }
    asset->objects.push_back(std::move(o));
  }
  for (std::size_t r = 0; r < refs.size(); ++r) {
    if (ref_match[r] < 0) {
      asset->objects.push_back(synthesized_object(refs[r], statics, s.type_sizes));
    }
  }
}

}  // namespace

SceneAsset build_scene_asset(const SceneSources& s) {
  SceneAsset asset;
  asset.floor_plan = s.floor_plan;
  asset.scene_num = s.scene_num;
  asset.room_type = room_type_of(s.scene_num);

  const std::set<std::string> none;
  const std::set<std::string>& movable_types = s.movable_types != nullptr ? *s.movable_types : none;
  std::vector<const MetadataObject*> statics;
  for (const MetadataObject& m : s.metadata) {
    if (m.flags.pickupable || movable_types.count(m.object_type) > 0) {
      asset.movables.push_back(movable_reference(m));
    } else {
      statics.push_back(&m);
    }
  }
  add_static_objects(s, movable_types, statics, &asset);
  grant_used_affordances(s.trajectories, &asset.objects);
  asset.floor_y = floor_height(asset.objects, s.trajectories);
  asset.ceiling_y = asset.floor_y + 2.6;
  asset.navigable = navigable_cells(s);
  set_fronts(s.layout, &asset);

  const MovableStarts starts = movable_starts(asset, s.trajectories);
  // (Before shelves become their boards: what stands on a shelf is in its box.)
  find_surface_levels(&asset.objects, starts.bottoms);
  for (StaticObject& o : asset.objects) {
    flatten_against_wall(&o);
    shelf_board(&o);
  }
  clip_basins(&asset.objects);
  clear_basins(&asset.objects);
  raise_lofts(&asset.objects);
  compute_walls(asset, starts.positions, &asset.walls);
  return asset;
}

}  // namespace hlsm
