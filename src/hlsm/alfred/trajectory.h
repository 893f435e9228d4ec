#pragma once
// ALFRED's traj_data.json, typed (docs/data.md). Test splits carry a reduced
// schema (scene, task_id, turk_annotations only): `has_plan()` tells which.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hlsm/alfred/task_type.h"
#include "hlsm/core/rle_mask.h"

namespace hlsm {

struct Vec3d {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

struct PddlParams {
  std::string object_target;
  std::string parent_target;
  std::string mrecep_target;
  std::string toggle_target;
  bool object_sliced = false;
};

// scene.init_action: a TeleportFull.
struct InitAction {
  std::string action;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  int rotation = 0;  // degrees: 0, 90, 180, 270
  int horizon = 0;   // degrees, positive looks down
  bool rotate_on_teleport = false;
};

struct ObjectPose {
  std::string object_name;  // Unity name "Type_hash", not an objectId
  Vec3d position;
  Vec3d rotation;  // degrees

  // The type part of the name ("Mug_291e6e8a" -> "Mug").
  std::string object_type() const;
};

struct ObjectToggle {
  std::string object_type;
  bool is_on = false;
};

struct Scene {
  std::string floor_plan;
  int scene_num = 0;
  long long random_seed = 0;
  InitAction init_action;
  std::vector<ObjectPose> object_poses;
  std::vector<ObjectToggle> object_toggles;
  bool dirty_and_empty = false;
};

// coordinateObjectId / coordinateReceptacleObjectId: [Type, [x, x, z, z, y, y]] in grid
// units (world / 0.25), a degenerate box around the object's position.
struct CoordinateObject {
  std::string type;
  std::array<double, 6> box{};
};

// GotoLocation's "loc|X|Z|R|H".
struct GridPose {
  int x = 0;         // grid units (x 0.25 m)
  int z = 0;         // grid units
  int rotation = 0;  // 0..3 (x 90 degrees, 0 faces +z)
  int horizon = 0;   // degrees
};

struct PlannerAction {
  std::string action;
  std::string object_id;
  std::string receptacle_object_id;
  std::string clean_object_id;
  std::optional<CoordinateObject> coordinate_object;
  std::optional<CoordinateObject> coordinate_receptacle_object;
  std::optional<bool> force_visible;
  std::optional<GridPose> location;  // GotoLocation
  std::optional<int> value;          // End
};

struct HighPddl {
  int high_idx = 0;
  std::string action;  // discrete_action.action: GotoLocation, PickupObject, ...
  std::vector<std::string> args;
  PlannerAction planner_action;
};

// The api_action of a low-level step.
struct ApiAction {
  std::string action;  // MoveAhead, RotateLeft, PickupObject, ...
  std::string object_id;
  std::string receptacle_object_id;
  std::optional<bool> force_action;
  std::optional<double> move_magnitude;
  std::optional<bool> place_stationary;
};

// discrete_action.args of an interaction.
struct InteractionArgs {
  AlfredBbox bbox{};
  std::vector<RleRun> mask;  // empty where the shared copy dropped it (all but valid_seen)
  std::array<int, 2> point{};
  bool has_mask = false;
};

struct LowAction {
  int high_idx = 0;
  ApiAction api_action;
  std::string discrete_action;  // MoveAhead_25, RotateLeft_90, PickupObject, ...
  std::optional<InteractionArgs> interaction;

  bool is_interaction() const { return interaction.has_value(); }
};

struct Annotation {
  std::string assignment_id;
  std::string task_desc;
  std::vector<std::string> high_descs;
  std::vector<int> votes;
};

struct Trajectory {
  std::filesystem::path path;  // the traj_data.json it came from
  std::string task_id;
  std::optional<TaskType> task_type;  // absent in test splits
  std::optional<PddlParams> pddl_params;
  std::vector<HighPddl> high_pddl;
  std::vector<LowAction> low_actions;
  Scene scene;
  std::vector<Annotation> annotations;

  // The key the split file uses: "<task_type>-...-<scene>/<trial>", or "<trial>" in tests.
  std::string split_key;

  bool has_plan() const { return task_type.has_value(); }
  int expert_length() const { return static_cast<int>(low_actions.size()); }
};

// Parses a GotoLocation string "loc|X|Z|R|H"; throws hlsm::Error if malformed.
GridPose parse_grid_pose(const std::string& location);

}  // namespace hlsm
