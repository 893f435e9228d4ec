#include "hlsm/learning/subgoal_dataset.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "hlsm/alfred/trajectory_reader.h"
#include "hlsm/core/error.h"
#include "hlsm/learning/oracle_replay.h"
#include "hlsm/mapping/object_voxels.h"

namespace hlsm {

namespace fs = std::filesystem;

std::string subgoal_dataset_stamp(const fs::path& shared_dir, const std::string& split) {
  const std::string stamp =
      scene_input_stamp(shared_dir) + "-subgoals" + std::to_string(kSubgoalDatasetVersion);
  return split == "train" ? stamp : stamp + "-" + split;
}

fs::path subgoal_dataset_path(const fs::path& cache_dir, const std::string& stamp,
                              std::size_t limit) {
  const std::string name = limit > 0 ? stamp + "_limit" + std::to_string(limit) : stamp;
  return cache_dir / "datasets" / "subgoals" / (name + ".bin");
}

namespace {

// The inventory as the simulator holds it: the held object's class.
int held_class(const World& world) {
  return world.held() >= 0 ? class_index(world.objects()[world.held()].type) : -1;
}

// The example of the interaction `action` before it executes: its target's class, and the
// target's voxels in the map as it is now (the frame the expert acted on included).
void fill_target(const OracleMapReplay& replay, const VoxelMap& map, const Action& action,
                 SubgoalExample* e) {
  const std::optional<SubgoalType> type = subgoal_type_of(action.type);
  if (!type) {
    throw Error("interaction " + std::string(action_name(action.type)) + " has no subgoal type");
  }
  e->type = *type;
  const int target = replay.world().resolve(action.object_id);
  if (target < 0) {
    throw Error(e->trajectory + ": the world has no object " + action.object_id);
  }
  const SimObject& object = replay.world().objects()[target];
  e->argument_class = class_index(object.type);
  std::vector<int> voxels = class_voxels_near_box(map, replay.frame(), object.box,
                                                  e->argument_class, kOverlappingVoxelReach);
  std::sort(voxels.begin(), voxels.end());
  e->argument_voxels.assign(voxels.begin(), voxels.end());
}

}  // namespace

bool collect_subgoal_examples(const SceneAsset& asset, const Trajectory& trajectory,
                              Renderer* renderer, std::vector<SubgoalExample>* out) {
  VoxelMap map;
  OracleMapReplay replay(asset, trajectory, renderer, &map);
  std::vector<SubgoalExample> examples;
  SubgoalExample next;  // the next subgoal's, from the start of its navigation segment
  bool segment_started = false;
  auto start_segment = [&] {
    next = SubgoalExample();
    next.trajectory = trajectory.split_key;
    next.subgoal_index = static_cast<int>(examples.size());
    next.map = SparseVoxelMap::capture(map);
    next.inventory_class = held_class(replay.world());
    for (const SubgoalExample& e : examples) {
      next.history_types.push_back(e.type);
      next.history_classes.push_back(e.argument_class);
    }
    segment_started = true;
  };
  replay.observe();
  for (std::size_t k = 0; k < replay.size(); ++k) {
    if (!segment_started && k >= OracleMapReplay::kInitTurns) {
      start_segment();
    }
    const Action& action = replay.action(k);
    if (is_interaction(action.type)) {
      next.low_action = OracleMapReplay::low_action(k);
      fill_target(replay, map, action, &next);
      examples.push_back(std::exchange(next, SubgoalExample()));
      segment_started = false;
    }
    if (!replay.step(k).success) {
      return false;
    }
    replay.observe();
  }
  if (!segment_started) {
    start_segment();
  }
  next.low_action = static_cast<int>(trajectory.low_actions.size());
  next.type = SubgoalType::kStop;
  examples.push_back(std::move(next));
  out->insert(out->end(), std::make_move_iterator(examples.begin()),
              std::make_move_iterator(examples.end()));
  return true;
}

SubgoalDataset build_subgoal_dataset(const SceneLibrary& library, const AlfredData& data,
                                     const std::string& split, std::size_t limit,
                                     Renderer* renderer, const std::string& stamp,
                                     const DatasetProgress& progress) {
  if (split != "train" && split != "valid_seen" && split != "valid_unseen") {
    throw Error(
        "a subgoal dataset is built from train (to fit) or valid_seen or valid_unseen "
        "(to measure), not " +
        split + ", which has no expert plans");
  }
  std::vector<std::string> tasks = data.split_file().split(split).trajectories();
  if (limit > 0 && limit < tasks.size()) {
    tasks.resize(limit);
  }
  SubgoalDataset dataset;
  dataset.stamp = stamp;
  dataset.limit = limit;
  TrajectoryReader reader;
  std::string scene;
  for (const std::string& task : tasks) {
    const Trajectory t = reader.read(data.trajectory_path(split, task), task);
    const SceneAsset& asset = library.scene(t.scene.floor_plan);
    if (scene != asset.floor_plan) {
      renderer->set_scene(asset);
      scene = asset.floor_plan;
    }
    if (!collect_subgoal_examples(asset, t, renderer, &dataset.examples)) {
      ++dataset.skipped;
    }
    ++dataset.trajectories;
    if (progress) {
      progress(dataset.trajectories, tasks.size());
    }
  }
  return dataset;
}

std::map<std::string, std::vector<std::string>> split_goals(const AlfredData& data,
                                                            const std::string& split) {
  std::map<std::string, std::vector<std::string>> goals;
  for (const Trajectory& t : data.load_split(split)) {
    for (const Annotation& a : t.annotations) {
      goals[t.split_key].push_back(a.task_desc);
    }
  }
  return goals;
}

CachedSubgoalDataset load_or_build_subgoal_dataset(const fs::path& shared_dir,
                                                   const fs::path& cache_dir, std::size_t limit,
                                                   bool force, const DatasetProgress& progress,
                                                   const std::string& split) {
  CachedSubgoalDataset out;
  const std::string stamp = subgoal_dataset_stamp(shared_dir, split);
  out.path = subgoal_dataset_path(cache_dir, stamp, limit);
  std::error_code ec;
  if (!force && fs::is_regular_file(out.path, ec)) {
    try {
      out.dataset = read_subgoal_dataset(out.path, stamp);
      return out;
    } catch (const DataError& e) {
      out.rebuild_reason = e.what();  // another format or a damaged file: rebuilt below
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const SceneLibrary library = SceneLibrary::open(shared_dir, cache_dir);
  const AlfredData data = AlfredData::open(shared_dir / "alfred");
  auto renderer = Renderer::create();
  out.dataset = build_subgoal_dataset(library, data, split, limit, renderer.get(), stamp, progress);
  write_subgoal_dataset(out.path, out.dataset);
  out.built = true;
  out.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace hlsm
