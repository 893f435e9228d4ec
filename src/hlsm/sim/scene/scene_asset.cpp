#include "hlsm/sim/scene/scene_asset.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "hlsm/core/error.h"

namespace hlsm {

using nlohmann::json;

namespace {

constexpr std::array<std::string_view, 4> kRoomNames = {"kitchen", "living_room", "bedroom",
                                                        "bathroom"};
constexpr std::array<std::string_view, 5> kMatchNames = {"exact", "nearest", "unreferenced",
                                                         "synthesized", "renamed"};

json vec(const Vec3& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json mat(const Mat3& m) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) {
    rows.push_back(json::array({m(r, 0), m(r, 1), m(r, 2)}));
  }
  return rows;
}

json flags_json(const ObjectFlags& f) {
  return {{"pickupable", f.pickupable},
          {"receptacle", f.receptacle},
          {"openable", f.openable},
          {"toggleable", f.toggleable},
          {"sliceable", f.sliceable}};
}

json typed_points_json(const std::map<std::string, Vec3>& points) {
  json out = json::object();
  for (const auto& [type, point] : points) {
    out[type] = vec(point);
  }
  return out;
}

json surface_drops_json(const std::vector<SurfaceDrop>& drops) {
  json out = json::array();
  for (const SurfaceDrop& d : drops) {
    out.push_back({{"x", d.x},
                   {"z", d.z},
                   {"rotation", d.rotation},
                   {"horizon", d.horizon},
                   {"object_type", d.object_type},
                   {"point", vec(d.point)}});
  }
  return out;
}

json box_json(const OrientedBox& b) {
  return {{"center", vec(b.center)}, {"axes", mat(b.axes)}, {"half_extents", vec(b.half_extents)}};
}

// Reading with errors that name the asset file and the JSON path.
class Reader {
 public:
  explicit Reader(const std::string& name) : name_(name) {}

  const json& at(const json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object()) {
      throw DataError(name_, path, "expected an object");
    }
    const auto it = j.find(key);
    if (it == j.end()) {
      throw DataError(name_, join(path, key), "missing");
    }
    return *it;
  }

  double number(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_number()) {
      throw DataError(name_, join(path, key), "expected a number");
    }
    return v.get<double>();
  }
  int integer(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_number_integer()) {
      throw DataError(name_, join(path, key), "expected an integer");
    }
    return v.get<int>();
  }
  bool boolean(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_boolean()) {
      throw DataError(name_, join(path, key), "expected a boolean");
    }
    return v.get<bool>();
  }
  std::string string(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_string()) {
      throw DataError(name_, join(path, key), "expected a string");
    }
    return v.get<std::string>();
  }
  const json& array(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_array()) {
      throw DataError(name_, join(path, key), "expected an array");
    }
    return v;
  }
  Vec3 vec3(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
        !v[2].is_number()) {
      throw DataError(name_, join(path, key), "expected [x, y, z]");
    }
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  }
  Mat3 mat3(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    Mat3 m;
    if (!v.is_array() || v.size() != 3) {
      throw DataError(name_, join(path, key), "expected a 3x3 matrix");
    }
    for (int r = 0; r < 3; ++r) {
      if (!v[r].is_array() || v[r].size() != 3) {
        throw DataError(name_, join(path, key), "expected a 3x3 matrix");
      }
      for (int c = 0; c < 3; ++c) {
        if (!v[r][c].is_number()) {
          throw DataError(name_, join(path, key), "expected a 3x3 matrix");
        }
        m(r, c) = v[r][c].get<double>();
      }
    }
    return m;
  }
  // An object of [x, y, z] by object type.
  std::map<std::string, Vec3> typed_points(const json& j, const std::string& key,
                                           const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_object()) {
      throw DataError(name_, join(path, key), "expected an object of [x, y, z] by type");
    }
    std::map<std::string, Vec3> out;
    for (const auto& [type, point] : v.items()) {
      out[type] = vec3(v, type, join(path, key));
    }
    return out;
  }
  OrientedBox box(const json& j, const std::string& key, const std::string& path) const {
    const json& b = at(j, key, path);
    const std::string p = join(path, key);
    OrientedBox box;
    box.center = vec3(b, "center", p);
    box.axes = mat3(b, "axes", p);
    box.half_extents = vec3(b, "half_extents", p);
    return box;
  }
  ObjectFlags flags(const json& j, const std::string& path) const {
    const json& f = at(j, "flags", path);
    const std::string p = join(path, "flags");
    return {boolean(f, "pickupable", p), boolean(f, "receptacle", p), boolean(f, "openable", p),
            boolean(f, "toggleable", p), boolean(f, "sliceable", p)};
  }

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw DataError(name_, path, problem);
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  const std::string& name_;
};

}  // namespace

RoomType room_type_of(int scene_num) {
  if (scene_num >= 400) {
    return RoomType::kBathroom;
  }
  if (scene_num >= 300) {
    return RoomType::kBedroom;
  }
  if (scene_num >= 200) {
    return RoomType::kLivingRoom;
  }
  return RoomType::kKitchen;
}

std::string_view room_type_name(RoomType type) {
  return kRoomNames[static_cast<int>(type)];
}

std::string_view id_match_name(IdMatch match) {
  return kMatchNames[static_cast<int>(match)];
}

const StaticObject* SceneAsset::find(const std::string& object_id) const {
  for (const StaticObject& o : objects) {
    if (o.object_id == object_id) {
      return &o;
    }
  }
  return nullptr;
}

std::string scene_asset_to_json(const SceneAsset& asset) {
  json objects = json::array();
  for (const StaticObject& o : asset.objects) {
    objects.push_back({{"object_id", o.object_id},
                       {"object_type", o.object_type},
                       {"source_id", o.source_id},
                       {"match", std::string(id_match_name(o.match))},
                       {"box", box_json(o.box)},
                       {"flags", flags_json(o.flags)},
                       {"is_open", o.is_open},
                       {"is_toggled", o.is_toggled},
                       {"front", vec(o.front)},
                       {"hinge", vec(o.hinge)},
                       {"drop_point", o.drop_point ? vec(*o.drop_point) : json(nullptr)},
                       {"drop_points_by_type", typed_points_json(o.drop_points_by_type)},
                       {"surface_drops", surface_drops_json(o.surface_drops)},
                       {"surface_levels", o.surface_levels}});
  }
  json movables = json::array();
  for (const MovableReference& m : asset.movables) {
    movables.push_back({{"object_type", m.object_type},
                        {"position", vec(m.position)},
                        {"half_extents", vec(m.half_extents)},
                        {"pivot_to_center", vec(m.pivot_to_center)},
                        {"local_axes", mat(m.local_axes)},
                        {"flags", flags_json(m.flags)},
                        {"is_open", m.is_open},
                        {"is_toggled", m.is_toggled},
                        {"slice_row", m.slice_row ? json{{"first", vec(m.slice_row->first)},
                                                         {"step", vec(m.slice_row->step)}}
                                                  : json(nullptr)},
                        {"settles", m.settles}});
  }
  json walls = json::array();
  for (const WallSegment& w : asset.walls) {
    walls.push_back(json::array({w.x0, w.z0, w.x1, w.z1}));
  }
  json out = {{"format_version", SceneAsset::kFormatVersion},
              {"floor_plan", asset.floor_plan},
              {"scene_num", asset.scene_num},
              {"room_type", std::string(room_type_name(asset.room_type))},
              {"input_stamp", asset.input_stamp},
              {"floor_y", asset.floor_y},
              {"ceiling_y", asset.ceiling_y},
              {"navigable", asset.navigable},
              {"walls", walls},
              {"objects", objects},
              {"movables", movables}};
  return out.dump(1);
}

namespace {

// The navigable grid cells, each an [x, z] pair of integers.
std::vector<std::array<int, 2>> read_navigable(const Reader& r, const json& root) {
  std::vector<std::array<int, 2>> out;
  const json& cells = r.array(root, "navigable", "");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const json& c = cells[i];
    if (!c.is_array() || c.size() != 2 || !c[0].is_number_integer() || !c[1].is_number_integer()) {
      r.fail("navigable[" + std::to_string(i) + "]", "expected [x, z] grid cell");
    }
    out.push_back({c[0].get<int>(), c[1].get<int>()});
  }
  return out;
}

// The wall segments, each [x0, z0, x1, z1].
std::vector<WallSegment> read_walls(const Reader& r, const json& root) {
  std::vector<WallSegment> out;
  const json& walls = r.array(root, "walls", "");
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const json& w = walls[i];
    if (!w.is_array() || w.size() != 4 ||
        !std::all_of(w.begin(), w.end(), [](const json& v) { return v.is_number(); })) {
      r.fail("walls[" + std::to_string(i) + "]", "expected [x0, z0, x1, z1] numbers");
    }
    out.push_back({w[0].get<double>(), w[1].get<double>(), w[2].get<double>(), w[3].get<double>()});
  }
  return out;
}

// An object's "match" field: one of kMatchNames.
IdMatch read_match(const Reader& r, const json& j, const std::string& p) {
  const std::string match = r.string(j, "match", p);
  for (std::size_t m = 0; m < kMatchNames.size(); ++m) {
    if (kMatchNames[m] == match) {
      return static_cast<IdMatch>(m);
    }
  }
  r.fail(p + ".match", "unknown match '" + match + "'");
}

// A surface's calibrated drop points, by agent pose and object type (see SurfaceDrop).
std::vector<SurfaceDrop> read_surface_drops(const Reader& r, const json& j, const std::string& p) {
  std::vector<SurfaceDrop> out;
  const json& drops = r.array(j, "surface_drops", p);
  for (std::size_t k = 0; k < drops.size(); ++k) {
    const std::string q = p + ".surface_drops[" + std::to_string(k) + "]";
    SurfaceDrop d;
    d.x = r.number(drops[k], "x", q);
    d.z = r.number(drops[k], "z", q);
    d.rotation = r.integer(drops[k], "rotation", q);
    d.horizon = r.integer(drops[k], "horizon", q);
    d.object_type = r.string(drops[k], "object_type", q);
    d.point = r.vec3(drops[k], "point", q);
    out.push_back(std::move(d));
  }
  return out;
}

// The world heights of the lower surfaces a receptacle's box takes in (a desk's hutch).
std::vector<double> read_surface_levels(const Reader& r, const json& j, const std::string& p) {
  std::vector<double> out;
  const json& levels = r.array(j, "surface_levels", p);
  for (std::size_t k = 0; k < levels.size(); ++k) {
    if (!levels[k].is_number()) {
      r.fail(p + ".surface_levels[" + std::to_string(k) + "]", "expected a number");
    }
    out.push_back(levels[k].get<double>());
  }
  return out;
}

// One of "objects" (at path `p`), its fields read in the order scene_asset_to_json writes
// them (a bad field throws a DataError naming its path).
StaticObject read_static_object(const Reader& r, const json& j, const std::string& p) {
  StaticObject o;
  o.object_id = r.string(j, "object_id", p);
  o.object_type = r.string(j, "object_type", p);
  o.source_id = r.string(j, "source_id", p);
  o.match = read_match(r, j, p);
  o.box = r.box(j, "box", p);
  o.flags = r.flags(j, p);
  o.is_open = r.boolean(j, "is_open", p);
  o.is_toggled = r.boolean(j, "is_toggled", p);
  o.front = r.vec3(j, "front", p);
  o.hinge = r.vec3(j, "hinge", p);
  if (const auto d = j.find("drop_point"); d != j.end() && !d->is_null()) {
    o.drop_point = r.vec3(j, "drop_point", p);
  }
  o.drop_points_by_type = r.typed_points(j, "drop_points_by_type", p);
  o.surface_drops = read_surface_drops(r, j, p);
  o.surface_levels = read_surface_levels(r, j, p);
  return o;
}

// One of "movables" (at path `p`).
MovableReference read_movable(const Reader& r, const json& j, const std::string& p) {
  MovableReference m;
  m.object_type = r.string(j, "object_type", p);
  m.position = r.vec3(j, "position", p);
  m.half_extents = r.vec3(j, "half_extents", p);
  m.pivot_to_center = r.vec3(j, "pivot_to_center", p);
  m.local_axes = r.mat3(j, "local_axes", p);
  m.flags = r.flags(j, p);
  m.is_open = r.boolean(j, "is_open", p);
  m.is_toggled = r.boolean(j, "is_toggled", p);
  if (const auto row = j.find("slice_row"); row != j.end() && !row->is_null()) {
    const std::string at = p + ".slice_row";
    m.slice_row = SliceRow{r.vec3(*row, "first", at), r.vec3(*row, "step", at)};
  }
  m.settles = r.boolean(j, "settles", p);
  return m;
}

}  // namespace

SceneAsset scene_asset_from_json(const std::string& text, const std::string& name) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw DataError(name, "", std::string("malformed JSON (") + e.what() + ")");
  }
  const Reader r(name);
  SceneAsset asset;
  const int version = r.integer(root, "format_version", "");
  if (version != SceneAsset::kFormatVersion) {
    r.fail("format_version", "asset format " + std::to_string(version) + ", expected " +
                                 std::to_string(SceneAsset::kFormatVersion) +
                                 " (rebuild with `hlsm sim build`)");
  }
  asset.floor_plan = r.string(root, "floor_plan", "");
  asset.scene_num = r.integer(root, "scene_num", "");
  asset.room_type = room_type_of(asset.scene_num);
  asset.input_stamp = r.string(root, "input_stamp", "");
  asset.floor_y = r.number(root, "floor_y", "");
  asset.ceiling_y = r.number(root, "ceiling_y", "");
  asset.navigable = read_navigable(r, root);
  asset.walls = read_walls(r, root);
  const json& objects = r.array(root, "objects", "");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    asset.objects.push_back(
        read_static_object(r, objects[i], "objects[" + std::to_string(i) + "]"));
  }
  const json& movables = r.array(root, "movables", "");
  for (std::size_t i = 0; i < movables.size(); ++i) {
    asset.movables.push_back(read_movable(r, movables[i], "movables[" + std::to_string(i) + "]"));
  }
  return asset;
}

}  // namespace hlsm
