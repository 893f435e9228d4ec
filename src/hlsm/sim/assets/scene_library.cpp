#include "hlsm/sim/assets/scene_library.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "hlsm/alfred/dataset.h"
#include "hlsm/alfred/layout.h"
#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"
#include "hlsm/sim/assets/scene_builder.h"
#include "hlsm/sim/assets/shape_calibration.h"
#include "hlsm/sim/assets/slice_calibration.h"

namespace hlsm {

namespace fs = std::filesystem;

namespace {

// Bumped whenever the builder's output changes for the same inputs.
constexpr int kBuilderVersion = 81;

void fnv(std::uint64_t* h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    *h ^= p[i];
    *h *= 1099511628211ULL;
  }
}

int scene_number(const std::string& floor_plan) {
  return std::atoi(floor_plan.c_str() + 9);
}

constexpr int kDropPointPasses = 2;

// Sets each receptacle's drop points to those found (none where none were).
void set_drop_points(std::vector<SceneAsset>* assets,
                     const std::map<std::string, std::map<std::string, DropPoints>>& drops) {
  const DropPoints none;
  for (SceneAsset& asset : *assets) {
    const auto d = drops.find(asset.floor_plan);
    for (StaticObject& o : asset.objects) {
      const DropPoints* found = &none;
      if (d != drops.end()) {
        if (const auto p = d->second.find(o.object_id); p != d->second.end()) {
          found = &p->second;
        }
      }
      o.drop_point = found->any;
      o.drop_points_by_type = found->by_type;
      o.surface_drops = found->on_surface;
    }
  }
}

}  // namespace

fs::path cache_directory(const std::string& flag) {
  if (!flag.empty()) {
    return flag;
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return fs::path(xdg) / "hlsm";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return fs::path(home) / ".cache" / "hlsm";
  }
  return fs::path(".cache") / "hlsm";
}

std::string scene_input_stamp(const fs::path& shared_dir) {
  // The data rule: only the floor plans' own data and the train split's annotations.
  std::vector<std::pair<std::string, fs::path>> files;
  // (The split file, which says which of train's trajectories count, by its size and time.)
  const fs::path roots[] = {shared_dir / "alfred" / "json_2.1.0" / "train",
                            shared_dir / "alfred" / "splits", shared_dir / "alfred" / "layouts",
                            shared_dir / "ai2thor"};
  for (const fs::path& root : roots) {
    require_directory(root, "building scenes");
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (entry.is_regular_file()) {
        files.emplace_back(entry.path().lexically_relative(shared_dir).string(), entry.path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  std::uint64_t h = 1469598103934665603ULL;
  fnv(&h, &kBuilderVersion, sizeof(kBuilderVersion));
  fnv(&h, &SceneAsset::kFormatVersion, sizeof(SceneAsset::kFormatVersion));
  for (const auto& [relative, path] : files) {
    const auto size = static_cast<std::uint64_t>(fs::file_size(path));
    const auto mtime = fs::last_write_time(path).time_since_epoch().count();
    fnv(&h, relative.data(), relative.size());
    fnv(&h, &size, sizeof(size));
    fnv(&h, &mtime, sizeof(mtime));
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(h));
  return text;
}

namespace {

// The movable shapes, calibrated in turn against train's recorded bboxes: the types'
// quarter turns and moves, then per scene the models turned from the type's, the types
// that float over what they start on, the basins' rims (before the drop points, which are
// kept in the basins' frames), the slices' rows and per scene their turns.
ShapeCalibration calibrate_shapes(const std::vector<const Trajectory*>& train,
                                  const std::map<std::string, const SceneAsset*>& by_name,
                                  std::vector<SceneAsset>* assets) {
  ShapeCalibration calibration = calibrate_movable_shapes(by_name, train);
  for (SceneAsset& asset : *assets) {
    turn_movables(&asset, calibration.turns());
    move_movables(&asset, calibration.moves());
  }
  const auto scene_turns = calibrate_scene_turns(by_name, train, &calibration.scene_turns);
  for (SceneAsset& asset : *assets) {
    if (const auto t = scene_turns.find(asset.floor_plan); t != scene_turns.end()) {
      turn_movables(&asset, t->second);
    }
  }
  const auto floating = calibrate_floating_types(by_name, train, &calibration.floating_types);
  for (SceneAsset& asset : *assets) {
    settle_movables(&asset, floating);
  }
  calibration.basin_rims = calibrate_basin_rims(by_name, train);
  for (SceneAsset& asset : *assets) {
    for (StaticObject& o : asset.objects) {
      if (const auto r = calibration.basin_rims.find(o.object_type);
          r != calibration.basin_rims.end() && r->second.lowered > 0.0) {
        o.box = lowered_top(o.box, r->second.lowered);
      }
    }
  }
  const auto slices = calibrate_slice_rows(by_name, train);
  for (SceneAsset& asset : *assets) {
    lay_slice_rows(&asset, slices);
  }
  calibration.slice_rows = slice_fits_json(slices);
  const auto slice_turns =
      calibrate_scene_slice_turns(by_name, train, slices, &calibration.scene_slice_turns);
  for (SceneAsset& asset : *assets) {
    if (const auto t = slice_turns.find(asset.floor_plan); t != slice_turns.end()) {
      turn_slice_rows(&asset, t->second);
    }
  }
  return calibration;
}

}  // namespace

std::vector<std::string> build_scene_assets(const fs::path& shared_dir, const fs::path& out_dir,
                                            const std::string& stamp,
                                            const std::vector<std::string>& only,
                                            const BuildProgress& progress) {
  const AlfredData data = AlfredData::open(shared_dir / "alfred");
  // The data rule: train's annotations alone shape the scenes; no other split is read.
  const std::vector<Trajectory> train = data.load_split("train");
  std::unordered_map<std::string, std::vector<const Trajectory*>> by_plan;
  std::vector<const Trajectory*> calibration_set;
  std::set<std::string> movable_types;
  for (const Trajectory& t : train) {
    by_plan[t.scene.floor_plan].push_back(&t);
    calibration_set.push_back(&t);
    for (const ObjectPose& p : t.scene.object_poses) {
      movable_types.insert(p.object_type());
    }
  }
  const auto type_sizes =
      load_type_sizes(shared_dir / "ai2thor" / "procthor" / "asset-database.json");
  std::vector<std::string> plans = only.empty() ? list_floor_plans(data.layouts_directory()) : only;
  fs::create_directories(out_dir);
  std::size_t done = 0;
  std::vector<SceneAsset> assets;
  for (const std::string& plan : plans) {
    SceneSources sources;
    sources.floor_plan = plan;
    sources.scene_num = scene_number(plan);
    sources.metadata =
        load_object_metadata(shared_dir / "ai2thor" / "object_metadata" / (plan + "_physics.json"));
    sources.layout = load_layout(data.layouts_directory(), plan);
    sources.trajectories = by_plan[plan];
    sources.movable_types = &movable_types;
    sources.type_sizes = &type_sizes;
    assets.push_back(build_scene_asset(sources));
    assets.back().input_stamp = stamp;
    if (progress) {
      progress(++done, plans.size() + 1);
    }
  }
  std::map<std::string, const SceneAsset*> by_name;
  for (const SceneAsset& a : assets) {
    by_name[a.floor_plan] = &a;
  }
  ShapeCalibration calibration = calibrate_shapes(calibration_set, by_name, &assets);
  // Twice: the samples are located on the plane of the height the placement puts the
  // object at, and the first pass places by the rule, without the drop points the replay
  // then uses.
  for (int pass = 0; pass < kDropPointPasses; ++pass) {
    set_drop_points(&assets, calibrate_drop_points(by_name, calibration_set));
  }
  for (SceneAsset& asset : assets) {
    for (const StaticObject& o : asset.objects) {
      calibration.surface_drops += static_cast<int>(o.surface_drops.size());
      calibration.drop_points += o.drop_point ? 1 : 0;
      calibration.typed_drop_points += static_cast<int>(o.drop_points_by_type.size());
    }
    write_file_atomically(out_dir / (asset.floor_plan + ".json"), scene_asset_to_json(asset));
  }
  measure_bbox_fidelity(by_name, calibration_set, &calibration);
  write_file_atomically(out_dir / "calibration.json", calibration.to_json());
  if (progress) {
    progress(++done, plans.size() + 1);
  }
  if (only.empty()) {
    const nlohmann::json index = {{"input_stamp", stamp}, {"floor_plans", plans}};
    write_file_atomically(out_dir / "index.json", index.dump(1));
  }
  return plans;
}

SceneLibrary SceneLibrary::open(const fs::path& shared_dir, const fs::path& cache_dir, bool rebuild,
                                const BuildProgress& progress) {
  const std::string stamp = scene_input_stamp(shared_dir);
  const fs::path dir = cache_dir / "scenes" / stamp;
  if (rebuild || !fs::exists(dir / "index.json")) {
    build_scene_assets(shared_dir, dir, stamp, {}, progress);
  }
  return from_directory(dir, stamp);
}

SceneLibrary SceneLibrary::from_directory(const fs::path& dir, const std::string& stamp) {
  SceneLibrary library;
  library.dir_ = dir;
  library.stamp_ = stamp;
  return library;
}

std::vector<std::string> SceneLibrary::floor_plans() const {
  std::vector<std::string> plans;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("FloorPlan", 0) == 0 && entry.path().extension() == ".json") {
      plans.push_back(entry.path().stem().string());
    }
  }
  std::sort(plans.begin(), plans.end(), [](const std::string& a, const std::string& b) {
    return scene_number(a) < scene_number(b);
  });
  return plans;
}

const SceneAsset& SceneLibrary::scene(const std::string& floor_plan) const {
  if (const auto it = loaded_.find(floor_plan); it != loaded_.end()) {
    return *it->second;
  }
  const fs::path path = dir_ / (floor_plan + ".json");
  if (!fs::exists(path)) {
    throw Error("unknown scene '" + floor_plan + "': no asset at " + path.string() +
                " (floor plans are FloorPlan1-30, 201-230, 301-330, 401-430)");
  }
  auto asset = std::make_shared<SceneAsset>(scene_asset_from_json(read_file(path), path.string()));
  if (asset->floor_plan != floor_plan) {
    throw DataError(path.string(), "floor_plan",
                    "holds '" + asset->floor_plan + "', expected '" + floor_plan + "'");
  }
  if (!stamp_.empty() && asset->input_stamp != stamp_) {
    throw DataError(path.string(), "input_stamp",
                    "stale asset (built from other inputs: " + asset->input_stamp + ", expected " +
                        stamp_ + "); rebuild with `hlsm sim build --force`");
  }
  return *loaded_.emplace(floor_plan, std::move(asset)).first->second;
}

}  // namespace hlsm
