#pragma once
// The simulator's world: objects with their state, the agent, the inventory and ALFRED's
// heated / cooled / cleaned sets, and the semantics of every action as AI2-THOR 2.1
// implements them under ALFRED's calls (docs/simulator.md). Geometric: visibility is decided
// on object boxes, except for a mask interaction, whose visibility comes from the rendered
// frame (set_frame_visibility).

#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "hlsm/alfred/goal_conditions.h"
#include "hlsm/core/geometry.h"
#include "hlsm/env/action.h"
#include "hlsm/sim/scene/scene_asset.h"

namespace hlsm {

inline constexpr double kGridSize = 0.25;
inline constexpr double kCameraHeight = 0.675;  // above the agent's y
inline constexpr double kVisibilityDistance = 1.5;
inline constexpr double kHorizontalFovDegrees = 60.0;
inline constexpr int kMinHorizon = -30;
inline constexpr int kMaxHorizon = 60;

struct AgentState {
  double x = 0.0;  // world metres, on the 0.25 m grid
  double y = 0.9;
  double z = 0.0;
  int rotation = 0;  // degrees: 0 faces +z, 90 faces +x
  int horizon = 30;  // degrees, positive looks down

  Vec3 camera_position() const { return {x, y + kCameraHeight, z}; }
  // Camera axes in the world: right, up, forward.
  Mat3 camera_axes() const;
  // The horizontal unit vector it faces.
  Vec3 forward() const;
  int cell_x() const;
  int cell_z() const;
};

struct SimObject {
  std::string id;
  std::string type;
  ObjectFlags flags;
  OrientedBox box;
  bool is_static = false;
  bool is_open = false;
  bool is_toggled = false;
  bool is_sliced = false;  // sliced: no longer physical (its slices replace it)
  Vec3 front = Vec3::Zero();
  Vec3 hinge = Vec3::Zero();
  std::optional<Vec3> drop_point;  // where what is put in comes to rest (box frame)
  std::map<std::string, Vec3> drop_points_by_type;  // as StaticObject
  std::vector<SurfaceDrop> surface_drops;           // as StaticObject
  std::vector<double> surface_levels;               // as StaticObject
  std::optional<SliceRow> slice_row;                // as MovableReference::slice_row
  int parent = -1;                                  // index of the receptacle it is in or on
};

// Why an action failed (or kNone).
enum class FailureReason {
  kNone,
  kBlocked,
  kHorizonLimit,
  kUnknownObject,
  kNotVisible,
  kNotPickupable,
  kHandFull,
  kHandEmpty,
  kNotReceptacle,
  kReceptacleClosed,
  kNotAccepted,
  kDoesNotFit,
  kNotOpenable,
  kAlreadyOpen,
  kAlreadyClosed,
  kNotToggleable,
  kAlreadyOn,
  kAlreadyOff,
  kMustBeClosed,
  kMustBeOff,
  kNotSliceable,
  kNoKnife,
  kAlreadySliced,
  kBadMask,
  kNoTarget,
  kInvalidAction,
};
std::string_view failure_reason_name(FailureReason reason);

struct StepResult {
  bool success = true;
  FailureReason reason = FailureReason::kNone;
  std::string message;    // ALFRED-style error text for a failed action
  std::string object_id;  // the object an interaction acted on

  static StepResult ok(std::string id = {}) {
    return {true, FailureReason::kNone, {}, std::move(id)};
  }
  static StepResult fail(FailureReason r, std::string message) {
    return {false, r, std::move(message), {}};
  }
};

// Whether what is put on a receptacle of this type goes in it (containers, basins) rather
// than on top (surfaces).
bool places_inside(std::string_view receptacle_type);

class World {
 public:
  World() = default;
  // The scene at ALFRED's reset: static objects of the asset, nothing movable yet.
  explicit World(const SceneAsset& asset);

  // Adds a movable object; returns its index. Its parent is set separately.
  int add_object(SimObject object);
  // Puts `child` in or on `parent` (-1: nothing); refuses (false) what would make a cycle.
  bool set_parent(int child, int parent);
  // Direct access for scene set-up (toggles at reset).
  SimObject& mutable_object(int index) { return objects_[index]; }
  void set_agent(const AgentState& agent) { agent_ = agent; }

  // Applies one action. Interactions name their target by objectId; a mask target must
  // be resolved to an id first (by the renderer's instance buffer).
  StepResult step(const Action& action);

  // Visibility of object `index` from the agent's current camera, AI2-THOR style: some
  // point of the object is inside the image, within 1.5 m of the agent horizontally, and
  // not hidden behind other geometry; nothing inside a closed container, nothing held.
  bool is_visible(int index) const;
  // Visibility from the rendered frame (visible_in_frame): while set, an object is visible
  // if it shows in the frame within reach, instead of by its box points. Set by whoever
  // sends a mask interaction for that one step, so that what the agent saw decides.
  void set_frame_visibility(std::vector<char> visible) { frame_visible_ = std::move(visible); }
  void clear_frame_visibility() { frame_visible_.reset(); }

  // Why `index` is not visible, for failure messages: how many of its points are near
  // enough, in the image, and which object hides the rest.
  std::string explain_visibility(int index) const;

  // ALFRED's view of the state, for the goal conditions (visibility computed now).
  WorldSnapshot snapshot() const;
  // The full state as JSON, for debugging.
  std::string to_json() const;

  const AgentState& agent() const { return agent_; }
  // Whether a point projects strictly inside the agent's camera image.
  bool in_camera_view(const Vec3& point) const;
  const std::vector<SimObject>& objects() const { return objects_; }
  // The object with exactly this id; -1 where none.
  int find(const std::string& id) const;
  // The object an objectId names: the one with that id, else (an id formatted by another
  // build of the scene, as ALFRED's plans are) the object of the id's type whose own id
  // lies nearest the id's position, within kIdReach; a slice's id resolves its whole
  // first. Actions resolve their ids so, at the time they are taken: a plan never has to
  // shape the scene to be replayed.
  static constexpr double kIdReach = 1.0;
  int resolve(const std::string& id) const;
  int held() const { return held_; }
  bool navigable(int cell_x, int cell_z) const;
  const std::set<std::string>& heated() const { return heated_; }
  const std::set<std::string>& cooled() const { return cooled_; }
  const std::set<std::string>& cleaned() const { return cleaned_; }
  // Objects (transitively) inside or on `index`.
  std::vector<int> contents(int index) const;
  // Receptacles (transitively) holding `index`, innermost first.
  std::vector<int> ancestors(int index) const;

 private:
  StepResult apply(const Action& action);
  void carry_held();
  void turn_held(double degrees);
  void turn_held_slice_to_face(const Vec3& front);
  StepResult move_ahead();
  StepResult look(int delta);
  StepResult pickup(int target);
  StepResult put(int receptacle);
  StepResult open_close(int target, bool open);
  StepResult toggle(int target, bool on);
  StepResult slice(int target);

  bool hidden_in_closed_container(int index) const;
  struct VisibilityCount {
    int points = 0;
    int near = 0;
    int in_view = 0;
    int clear = 0;
    std::string occluder;
  };
  VisibilityCount count_visible_points(int index, bool stop_at_first) const;
  // Moves an object and everything on or in it by `offset`.
  void translate(int index, const Vec3& offset);
  std::optional<Vec3> placement(int object, int receptacle) const;
  // Where in a container or basin `object` (half extents `half` in its frame, its centre
  // within `room` of the middle) goes when `preferred` (in the container's frame) would cut
  // into what already lies there; in a basin, on top of the flat things under it.
  Vec3 beside_what_lies_there(int object, int container, const Vec3& preferred, const Vec3& half,
                              const Vec3& room) const;

  std::vector<SimObject> objects_;
  std::unordered_map<std::string, int> by_id_;
  std::unordered_set<long long> navigable_;
  AgentState agent_;
  int held_ = -1;
  std::set<std::string> heated_;
  std::set<std::string> cooled_;
  std::set<std::string> cleaned_;
  std::optional<std::vector<char>> frame_visible_;
};

}  // namespace hlsm
