#pragma once
// A compiled scene: one of ALFRED's 120 floor plans as the simulator loads it. Built once
// by the scene builder from ALFRED's layouts and trajectories and AI2-THOR's object
// metadata, stored as JSON in the asset cache (docs/scene_assets.md).

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "hlsm/core/geometry.h"

namespace hlsm {

enum class RoomType { kKitchen, kLivingRoom, kBedroom, kBathroom };

// Kitchens 1-30, living rooms 201-230, bedrooms 301-330, bathrooms 401-430.
RoomType room_type_of(int scene_num);
std::string_view room_type_name(RoomType type);

struct ObjectFlags {
  bool pickupable = false;
  bool receptacle = false;
  bool openable = false;
  bool toggleable = false;
  bool sliceable = false;

  bool interactable() const {
    return pickupable || receptacle || openable || toggleable || sliceable;
  }
};

// How a static object's ALFRED id was tied to the AI2-THOR metadata.
// kRenamed: a metadata object of another type at the id's place (AI2-THOR renamed the
// furniture after 2.1.0: a Dresser became a SideTable, a DiningTable a Desk).
enum class IdMatch { kExact, kNearest, kUnreferenced, kSynthesized, kRenamed };
std::string_view id_match_name(IdMatch match);

// Where the recorded bboxes show an object of `object_type` that the expert put on a
// surface from the pose (x, z, rotation, horizon) came to rest: the horizontal position,
// in the surface box's frame (`point`'s y unused), of the middle of its edge nearest the
// agent, its centre less its half extent along the agent's facing. On a surface, where
// AI2-THOR puts an object depends on where the agent stands (its spawn points are tried
// nearest the agent first), and from the same pose objects' near edges land near the same
// line, a small object nearer the agent than a large one's centre.
struct SurfaceDrop {
  double x = 0.0;
  double z = 0.0;
  int rotation = 0;
  int horizon = 0;
  std::string object_type;
  Vec3 point = Vec3::Zero();
};

// An object that stays where the scene puts it: receptacles, appliances, furniture.
struct StaticObject {
  std::string object_id;  // ALFRED's id where ALFRED refers to it, else the metadata's
  std::string object_type;
  std::string source_id;  // the metadata object it came from; empty if synthesized
  IdMatch match = IdMatch::kUnreferenced;
  OrientedBox box;  // closed shape
  ObjectFlags flags;
  bool is_open = false;
  bool is_toggled = false;
  // For openables: the horizontal direction the front faces (towards where an agent
  // stands to open it), from which open shapes are derived.
  Vec3 front = Vec3::Zero();
  // For hinged openables (fridges, cabinets, microwaves, safes): the horizontal direction,
  // along the front, of the edge the door turns on.
  Vec3 hinge = Vec3::Zero();
  // For containers and basins where train's recorded bboxes show it: where what is put in
  // comes to rest (the bottom centre of the object), in the box's frame.
  std::optional<Vec3> drop_point;
  // The same for the object types that come to rest elsewhere (AI2-THOR tries its spawn
  // points in a fixed order, so where an object lands depends on its shape).
  std::map<std::string, Vec3> drop_points_by_type;
  // For surfaces, where objects put from a given pose come to rest (see SurfaceDrop).
  std::vector<SurfaceDrop> surface_drops;
  // For surfaces whose box takes in more than their top (a desk's hutch, a TV stand's
  // lower shelf): the heights (world y) of the lower surfaces objects rest on.
  std::vector<double> surface_levels;
};

// How a sliceable object's slices lie: the k-th (from 1) is centred at (first + (k - 1) *
// step) times the whole box's half extents, in its frame, and is as thick as a step.
struct SliceRow {
  Vec3 first = Vec3::Zero();
  Vec3 step = Vec3::Zero();
};

// A movable object of the metadata: the size, pivot and flags that a trajectory's
// object_poses entry of the same type takes on (nearest reference of that type wins).
struct MovableReference {
  std::string object_type;
  Vec3 position = Vec3::Zero();  // pivot in the metadata's scene
  Vec3 half_extents = Vec3::Zero();
  Vec3 pivot_to_center = Vec3::Zero();  // in the object's own (yaw-only) frame
  Mat3 local_axes = Mat3::Identity();   // box axes in the object's own (yaw-only) frame
  ObjectFlags flags;
  bool is_open = false;
  bool is_toggled = false;
  // Where its slices lie (sliceable objects), calibrated (shape_calibration.h); without
  // one, they are cut along the longer horizontal box axis.
  std::optional<SliceRow> slice_row;
  // Whether the type's 2.1 pivot stands above where its model rests, so that its posed box
  // floats over the surface it lies on (knives 2.4 cm, the median): such an object is
  // lowered onto that surface at the reset (see calibrate_floating_types).
  bool settles = false;
};

// A wall piece along the edge of a 0.25 m cell: from (x0, z0) to (x1, z1), world metres.
struct WallSegment {
  double x0 = 0.0;
  double z0 = 0.0;
  double x1 = 0.0;
  double z1 = 0.0;
};

struct SceneAsset {
  static constexpr int kFormatVersion = 7;

  std::string floor_plan;
  int scene_num = 0;
  RoomType room_type = RoomType::kKitchen;
  std::string input_stamp;  // identifies the inputs it was built from
  double floor_y = 0.0;
  double ceiling_y = 2.5;
  std::vector<StaticObject> objects;
  std::vector<MovableReference> movables;
  std::vector<std::array<int, 2>> navigable;  // grid cells (x / 0.25, z / 0.25), sorted
  std::vector<WallSegment> walls;

  const StaticObject* find(const std::string& object_id) const;
};

// JSON text of an asset, and back. Parsing validates every field and the format version;
// errors name `name` and the field.
std::string scene_asset_to_json(const SceneAsset& asset);
SceneAsset scene_asset_from_json(const std::string& text, const std::string& name);

}  // namespace hlsm
