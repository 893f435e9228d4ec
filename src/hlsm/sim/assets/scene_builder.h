#pragma once
// Compiles a floor plan into a SceneAsset from the data: AI2-THOR's object metadata
// (boxes, flags, states), ALFRED's layout (reachable cells, openable poses) and the train
// split's trajectories of the floor plan (the static objectIds they name, the cells the
// experts visit, where their objects start). No other split's annotations reach it.

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "hlsm/alfred/layout.h"
#include "hlsm/alfred/trajectory.h"
#include "hlsm/sim/scene/scene_asset.h"

namespace hlsm {

// AI2-THOR's metadata of one floor plan (object_metadata/FloorPlanN_physics.json), reduced
// to what the builder needs.
struct MetadataObject {
  std::string object_id;
  std::string object_type;
  std::string asset_id;
  Vec3 position = Vec3::Zero();
  Vec3 rotation = Vec3::Zero();  // degrees
  OrientedBox box;               // oriented box where given, else the axis-aligned one
  ObjectFlags flags;
  bool is_open = false;
  bool is_toggled = false;
};

std::vector<MetadataObject> load_object_metadata(const std::filesystem::path& path);

// Typical half extents per object type (median over AI2-THOR's asset database), for ids
// ALFRED names that the metadata lacks.
std::map<std::string, Vec3> load_type_sizes(const std::filesystem::path& asset_database);

struct SceneSources {
  std::string floor_plan;
  int scene_num = 0;
  std::vector<MetadataObject> metadata;
  Layout layout;
  std::vector<const Trajectory*> trajectories;  // train's trajectories of this floor plan
  // The types train's episodes pose as movable objects (in any floor plan).
  const std::set<std::string>* movable_types = nullptr;
  const std::map<std::string, Vec3>* type_sizes = nullptr;
};

SceneAsset build_scene_asset(const SceneSources& sources);

// The grid cells an expert trajectory stands on, dead-reckoned from init_action.
std::vector<std::array<int, 2>> expert_cells(const Trajectory& trajectory);

}  // namespace hlsm
