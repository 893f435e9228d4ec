#include "hlsm/sim/world/world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "hlsm/core/frames.h"
#include "hlsm/core/object_id.h"
#include "hlsm/core/ontology.h"
#include "hlsm/sim/scene/receptacle_rules.h"

namespace hlsm {

namespace {

long long cell_key(int x, int z) {
  return (static_cast<long long>(x) << 32) ^ (z & 0xffffffffLL);
}

constexpr std::array<std::string_view, 26> kReasonNames = {
    "none",           "blocked",      "horizon_limit",  "unknown_object", "not_visible",
    "not_pickupable", "hand_full",    "hand_empty",     "not_receptacle", "receptacle_closed",
    "not_accepted",   "does_not_fit", "not_openable",   "already_open",   "already_closed",
    "not_toggleable", "already_on",   "already_off",    "must_be_closed", "must_be_off",
    "not_sliceable",  "no_knife",     "already_sliced", "bad_mask",       "no_target",
    "invalid_action"};

// Objects whose box is a fair stand-in for their solid shape, so that they hide what is
// behind them. Furniture that things rest on or in (counters, tables, shelves, sinks, beds)
// is not: its box encloses the very objects placed on it.
bool occludes(std::string_view type) {
  return type == "Fridge" || type == "Cabinet" || type == "Drawer" || type == "Microwave" ||
         type == "Safe" || type == "CoffeeMachine" || type == "Toaster" || type == "Television" ||
         type == "LaundryHamper" || type == "GarbageCan";
}

// How a receptacle holds what is put in it.
enum class Placement { kOn, kIn, kBowl };

// Where ALFRED's frames show what was put in a container, measured against train's
// recorded bboxes (docs/simulator.md, "Calibration").
constexpr double kMicrowaveFloor = 0.10;   // above the bottom of a Microwave's box
constexpr double kShelfBelowAgent = 0.18;  // a fridge shelf under the agent's y
constexpr double kMinSlice = 0.005;        // half the thickness of the thinnest slice
constexpr double kSamePose = 0.01;         // metres: agent positions this close are one pose
// Boxes over-approximate round and hollow shapes: boxes that overlap by less than this on
// some axis do not collide (an apple slice beside a microwave's egg).
constexpr double kCollisionSlack = 0.02;
// Where AI2-THOR skips an occupied spawn point, ALFRED's frames show the object beside the
// occupant at the same depth from the agent: a step in depth costs as much as five across.
constexpr double kDepthCost = 25.0;
// In a basin, what lies flat (cutlery: boxes under 2 cm high) does not take a spawn point:
// AI2-THOR drops its spawn points onto what lies under them, so what is put over it rests
// on it.
constexpr double kFlatHalfHeight = 0.01;
constexpr int kFreePointSteps = 48;  // per axis, over the container's floor

Placement placement_of(std::string_view type) {
  if (type == "SinkBasin" || type == "BathtubBasin" || type == "Pot" || type == "Pan" ||
      type == "Bowl" || type == "Cup" || type == "Mug") {
    return Placement::kBowl;
  }
  return is_container_type(type) ? Placement::kIn : Placement::kOn;
}

// Whether a point in camera coordinates (right, up, forward) projects strictly inside the
// square image.
bool inside_image(const Vec3& c) {
  static const double tan_half = std::tan(kHorizontalFovDegrees / 2.0 * kDegToRad);
  return c.z() > 1e-6 && std::abs(c.x()) < c.z() * tan_half && std::abs(c.y()) < c.z() * tan_half;
}

// Sample points of a box standing for AI2-THOR's visibility points, which are spread over
// an object: a grid over the box, pulled slightly inwards, about 0.3 m apart on large
// objects (an L-shaped counter's box is metres long) and at least its corners and centre.
std::vector<Vec3> visibility_points(const OrientedBox& box) {
  int n[3];
  for (int k = 0; k < 3; ++k) {
    n[k] = std::clamp(static_cast<int>(std::ceil(2.0 * box.half_extents[k] / 0.3)), 2, 8) + 1;
  }
  std::vector<Vec3> points = {box.center};
  points.reserve(1 + n[0] * n[1] * n[2]);
  const Vec3 h = box.half_extents * 0.9;
  for (int i = 0; i < n[0]; ++i) {
    for (int j = 0; j < n[1]; ++j) {
      for (int k = 0; k < n[2]; ++k) {
        const Vec3 f(2.0 * i / (n[0] - 1) - 1.0, 2.0 * j / (n[1] - 1) - 1.0,
                     2.0 * k / (n[2] - 1) - 1.0);
        points.push_back(box.to_world(f.cwiseProduct(h)));
      }
    }
  }
  return points;
}

std::string slice_type(const std::string& type) {
  return type == "Egg" ? "EggCracked" : type + "Sliced";
}

}  // namespace

std::string_view failure_reason_name(FailureReason reason) {
  return kReasonNames[static_cast<int>(reason)];
}

Mat3 AgentState::camera_axes() const {
  const double r = rotation * kDegToRad;
  const double h = horizon * kDegToRad;
  Mat3 axes;
  axes.col(0) = Vec3(std::cos(r), 0.0, -std::sin(r));                                      // right
  axes.col(1) = Vec3(std::sin(r) * std::sin(h), std::cos(h), std::cos(r) * std::sin(h));   // up
  axes.col(2) = Vec3(std::sin(r) * std::cos(h), -std::sin(h), std::cos(r) * std::cos(h));  // fwd
  return axes;
}

Vec3 AgentState::forward() const {
  const double r = rotation * kDegToRad;
  return {std::sin(r), 0.0, std::cos(r)};
}

int AgentState::cell_x() const {
  return static_cast<int>(std::lround(x / kGridSize));
}
int AgentState::cell_z() const {
  return static_cast<int>(std::lround(z / kGridSize));
}

World::World(const SceneAsset& asset) {
  for (const StaticObject& s : asset.objects) {
    SimObject o;
    o.id = s.object_id;
    o.type = s.object_type;
    o.flags = s.flags;
    o.box = s.box;
    o.is_static = true;
    o.is_open = s.is_open;
    o.is_toggled = s.is_toggled;
    o.front = s.front;
    o.hinge = s.hinge;
    o.drop_point = s.drop_point;
    o.drop_points_by_type = s.drop_points_by_type;
    o.surface_drops = s.surface_drops;
    o.surface_levels = s.surface_levels;
    add_object(std::move(o));
  }
  for (const auto& c : asset.navigable) {
    navigable_.insert(cell_key(c[0], c[1]));
  }
}

int World::add_object(SimObject object) {
  const int index = static_cast<int>(objects_.size());
  by_id_[object.id] = index;
  objects_.push_back(std::move(object));
  return index;
}

bool World::set_parent(int child, int parent) {
  // A receptacle can't end up inside what it holds.
  for (int p = parent; p >= 0; p = objects_[p].parent) {
    if (p == child) {
      return false;
    }
  }
  objects_[child].parent = parent;
  return true;
}

int World::find(const std::string& id) const {
  const auto it = by_id_.find(id);
  return it == by_id_.end() ? -1 : it->second;
}

int World::resolve(const std::string& id) const {
  if (const int exact = find(id); exact >= 0) {
    return exact;
  }
  const auto wanted = try_parse_object_id(id);
  if (!wanted) {
    return -1;
  }
  if (wanted->is_slice()) {
    const int whole = resolve(id.substr(0, id.rfind('|')));
    return whole < 0 ? -1 : find(objects_[whole].id + "|" + wanted->part);
  }
  const std::string type = wanted->object_type();
  const Vec3 at(wanted->x, wanted->y, wanted->z);
  int best = -1;
  double best_distance = kIdReach;
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i) {
    if (objects_[i].type != type) {
      continue;
    }
    const auto own = try_parse_object_id(objects_[i].id);
    const double d = own ? (Vec3(own->x, own->y, own->z) - at).norm() : 1e30;
    if (d <= best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best;
}

bool World::navigable(int cell_x, int cell_z) const {
  return navigable_.count(cell_key(cell_x, cell_z)) > 0;
}

std::vector<int> World::contents(int index) const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i) {
    for (int p = objects_[i].parent; p >= 0; p = objects_[p].parent) {
      if (p == index) {
        out.push_back(i);
        break;
      }
    }
  }
  return out;
}

std::vector<int> World::ancestors(int index) const {
  std::vector<int> out;
  for (int p = objects_[index].parent; p >= 0; p = objects_[p].parent) {
    out.push_back(p);
  }
  return out;
}

bool World::hidden_in_closed_container(int index) const {
  for (int p : ancestors(index)) {
    if (objects_[p].flags.openable && !objects_[p].is_open && hides_contents(objects_[p].type)) {
      return true;
    }
  }
  return false;
}

bool World::is_visible(int index) const {
  if (frame_visible_) {
    return index >= 0 && index < static_cast<int>(frame_visible_->size()) &&
           (*frame_visible_)[index] != 0 && index != held_ && !objects_[index].is_sliced &&
           !hidden_in_closed_container(index);
  }
  return count_visible_points(index, true).clear > 0;
}

std::string World::explain_visibility(int index) const {
  const SimObject& o = objects_[index];
  if (index == held_) {
    return o.id + " is held";
  }
  if (o.is_sliced) {
    return o.id + " has been sliced";
  }
  if (hidden_in_closed_container(index)) {
    return o.id + " is inside a closed container";
  }
  if (frame_visible_) {
    return o.id + " is not visible: not in the frame within 1.5 m";
  }
  const VisibilityCount c = count_visible_points(index, false);
  std::string text = o.id + " is not visible: of " + std::to_string(c.points) + " points, " +
                     std::to_string(c.near) + " within 1.5 m, " + std::to_string(c.in_view) +
                     " of those in the image";
  if (!c.occluder.empty()) {
    text += ", hidden by " + c.occluder;
  }
  return text;
}

World::VisibilityCount World::count_visible_points(int index, bool stop_at_first) const {
  VisibilityCount count;
  const SimObject& target = objects_[index];
  if (target.is_sliced || index == held_ || hidden_in_closed_container(index)) {
    return count;
  }
  const std::vector<int> holders = ancestors(index);
  if (held_ >= 0 && std::find(holders.begin(), holders.end(), held_) != holders.end()) {
    return count;
  }
  const Vec3 camera = agent_.camera_position();
  const Mat3 axes = agent_.camera_axes();
  for (const Vec3& p : visibility_points(target.box)) {
    ++count.points;
    // AI2-THOR measures the reach horizontally from the agent.
    const double dx = p.x() - agent_.x;
    const double dz = p.z() - agent_.z;
    if (dx * dx + dz * dz >= kVisibilityDistance * kVisibilityDistance) {
      continue;
    }
    ++count.near;
    const Vec3 d = p - camera;
    if (!inside_image(axes.transpose() * d)) {
      continue;
    }
    ++count.in_view;
    // Occlusion by static geometry; containers of the target and boxes holding the camera
    // or the point itself do not occlude.
    int blocker = -1;
    for (int j = 0; j < static_cast<int>(objects_.size()) && blocker < 0; ++j) {
      const SimObject& o = objects_[j];
      if (j == index || !o.is_static || !occludes(o.type) ||
          std::find(holders.begin(), holders.end(), j) != holders.end()) {
        continue;
      }
      if (o.box.contains(p, 0.02) || o.box.contains(camera, 0.02)) {
        continue;
      }
      // A box entered within 10 cm of the point is one the object rests against, whose
      // box over-approximates it, not one in front of it.
      const double t_max = std::max(0.0, 1.0 - 0.1 / d.norm());
      if (o.box.intersect_ray(camera, d, 1e-3, t_max)) {
        blocker = j;
      }
    }
    if (blocker < 0) {
      ++count.clear;
      if (stop_at_first) {
        return count;
      }
    } else if (count.occluder.empty()) {
      count.occluder = objects_[blocker].id;
    }
  }
  return count;
}

StepResult World::step(const Action& action) {
  StepResult result = apply(action);
  if (held_ >= 0 && result.success) {
    carry_held();
  }
  return result;
}

void World::turn_held(double degrees) {
  // AI2-THOR's hand holds the object: it turns with the agent (a ladle taken lengthwise
  // is put down crosswise after a quarter turn).
  if (held_ < 0) {
    return;
  }
  const Mat3 turn = yaw_rotation(degrees);
  const Vec3 pivot = objects_[held_].box.center;
  std::vector<int> turned = contents(held_);
  turned.push_back(held_);
  for (int i : turned) {
    OrientedBox& b = objects_[i].box;
    b.center = pivot + turn * (b.center - pivot);
    b.axes = turn * b.axes;
  }
}

void World::turn_held_slice_to_face(const Vec3& front) {
  // A slice's cut faces are across its thinnest axis; turn that axis, about the vertical,
  // onto the horizontal `front`.
  OrientedBox& b = objects_[held_].box;
  int thin = 0;
  b.half_extents.minCoeff(&thin);
  const Vec3 axis = b.axes.col(thin);
  const Vec3 along(axis.x(), 0.0, axis.z());
  if (along.squaredNorm() < 1e-12) {
    return;  // lying flat: its faces are already towards the top
  }
  const double angle = std::atan2(along.cross(front).y(), along.dot(front));
  turn_held(angle / kDegToRad);
}

void World::carry_held() {
  // In the hand: in front of and below the camera, turning with the agent (not drawn, as
  // in ALFRED, but its position stays meaningful).
  const Vec3 hand = agent_.camera_position() + 0.4 * agent_.forward() - Vec3(0.0, 0.3, 0.0);
  translate(held_, hand - objects_[held_].box.center);
}

StepResult World::apply(const Action& action) {
  switch (action.type) {
    case ActionType::kMoveAhead:
      return move_ahead();
    case ActionType::kRotateLeft:
      agent_.rotation = (agent_.rotation + 270) % 360;
      turn_held(-90.0);
      return StepResult::ok();
    case ActionType::kRotateRight:
      agent_.rotation = (agent_.rotation + 90) % 360;
      turn_held(90.0);
      return StepResult::ok();
    case ActionType::kLookUp:
      return look(-15);
    case ActionType::kLookDown:
      return look(15);
    case ActionType::kStop:
      return StepResult::fail(FailureReason::kInvalidAction, "Stop is not an environment action");
    default:
      break;
  }
  if (action.object_id.empty()) {
    return StepResult::fail(action.mask ? FailureReason::kBadMask : FailureReason::kNoTarget,
                            action.mask ? "Bad interact mask. Couldn't locate target object"
                                        : "interaction without a target object");
  }
  const int target = resolve(action.object_id);
  if (target < 0) {
    return StepResult::fail(FailureReason::kUnknownObject,
                            "object " + action.object_id + " not found in the scene");
  }
  StepResult result;
  switch (action.type) {
    case ActionType::kPickupObject:
      result = pickup(target);
      break;
    case ActionType::kPutObject:
      result = put(target);
      break;
    case ActionType::kOpenObject:
      result = open_close(target, true);
      break;
    case ActionType::kCloseObject:
      result = open_close(target, false);
      break;
    case ActionType::kToggleObjectOn:
      result = toggle(target, true);
      break;
    case ActionType::kToggleObjectOff:
      result = toggle(target, false);
      break;
    case ActionType::kSliceObject:
      result = slice(target);
      break;
    default:
      return StepResult::fail(FailureReason::kInvalidAction, "unsupported action");
  }
  if (result.success) {
    result.object_id = objects_[target].id;
  }
  return result;
}

StepResult World::move_ahead() {
  const auto step = grid_forward(agent_.rotation);
  const int x = agent_.cell_x() + step[0];
  const int z = agent_.cell_z() + step[1];
  if (!navigable(x, z)) {
    return StepResult::fail(FailureReason::kBlocked, "MoveAhead blocked: no free cell ahead");
  }
  agent_.x = x * kGridSize;
  agent_.z = z * kGridSize;
  return StepResult::ok();
}

StepResult World::look(int delta) {
  const int horizon = agent_.horizon + delta;
  if (horizon < kMinHorizon || horizon > kMaxHorizon) {
    return StepResult::fail(FailureReason::kHorizonLimit,
                            delta > 0 ? "can't LookDown below the min horizon angle"
                                      : "can't LookUp above the max horizon angle");
  }
  agent_.horizon = horizon;
  return StepResult::ok();
}

StepResult World::pickup(int target) {
  SimObject& o = objects_[target];
  if (held_ >= 0) {
    return StepResult::fail(FailureReason::kHandFull, "hand is not empty");
  }
  if (!o.flags.pickupable || o.is_sliced) {
    return StepResult::fail(FailureReason::kNotPickupable, o.id + " can't be picked up");
  }
  if (!is_visible(target)) {
    return StepResult::fail(FailureReason::kNotVisible, explain_visibility(target));
  }
  // Whatever rests on or in it comes along.
  o.parent = -1;
  held_ = target;
  return StepResult::ok();
}

bool World::in_camera_view(const Vec3& point) const {
  return inside_image(agent_.camera_axes().transpose() * (point - agent_.camera_position()));
}

namespace {

// A surface's calibrated point for what is put on it from the agent's pose: the one for
// the type, else the one for any type.
std::optional<Vec3> surface_drop_point(const SimObject& surface, const std::string& type,
                                       const AgentState& agent) {
  const SurfaceDrop* best = nullptr;
  for (const SurfaceDrop& d : surface.surface_drops) {
    const bool here = d.rotation == agent.rotation && d.horizon == agent.horizon &&
                      std::abs(d.x - agent.x) < kSamePose && std::abs(d.z - agent.z) < kSamePose;
    if (here && (d.object_type == type || (d.object_type.empty() && best == nullptr))) {
      best = &d;
    }
  }
  return best != nullptr ? std::optional<Vec3>(best->point) : std::nullopt;
}

// A container's or basin's calibrated drop point for the type, else for any type.
std::optional<Vec3> drop_point(const SimObject& receptacle, const std::string& type) {
  const auto typed = receptacle.drop_points_by_type.find(type);
  return typed != receptacle.drop_points_by_type.end() ? std::optional<Vec3>(typed->second)
                                                       : receptacle.drop_point;
}

// The vertical range a placed object's centre may take, in the receptacle's frame.
struct VerticalRange {
  double low = 0.0;
  double high = 0.0;
};

// Where `mode` first puts an object (half extents `half` along the receptacle's axes) on or
// in `receptacle`: sets `local`'s height (inside or in a basin, centres it too) and returns
// the vertical range its centre may take there.
VerticalRange rest_by_mode(const SimObject& receptacle, Placement mode, const Vec3& half,
                           const Vec3& agent_local, double agent_y, Vec3* local) {
  const OrientedBox& r = receptacle.box;
  VerticalRange range;
  switch (mode) {
    case Placement::kOn: {
      // On its top or, where its box takes in lower surfaces (a desk's hutch), on the one
      // nearest the agent's height, where an arm puts things.
      double top = r.half_extents.y();
      for (double level : receptacle.surface_levels) {
        const double y = level - r.center.y();
        if (std::abs(level - agent_y) < std::abs(top + r.center.y() - agent_y)) {
          top = y;
        }
      }
      range.low = range.high = local->y() = top + half.y();
      break;
    }
    case Placement::kBowl:
      // What is put in a basin (a sink, a bowl, a pot) comes to rest at its bottom, in the
      // middle, not against the rim nearest the agent where the rim would hide it.
      local->x() = 0.0;
      local->z() = 0.0;
      range.low = range.high = local->y() = -r.half_extents.y() + half.y();
      break;
    case Placement::kIn: {
      // Inside containers ALFRED's recorded frames show objects in the middle (the median
      // over train's bboxes is within 1 cm of the box centre, horizontally), on the floor a
      // Microwave's box sets 0.10 m above its bottom, in a fridge on a shelf about
      // kShelfBelowAgent under the agent's height, and elsewhere (a garbage can, a drawer,
      // a cabinet) at the bottom, which has no shelves.
      local->x() = 0.0;
      local->z() = 0.0;
      const bool microwave = receptacle.type == "Microwave";
      const bool fridge = receptacle.type == "Fridge";
      range.low = -r.half_extents.y() + (microwave ? kMicrowaveFloor : 0.0) + half.y();
      range.high = std::max(range.low, r.half_extents.y() - half.y());
      local->y() =
          fridge ? std::clamp(agent_local.y() - kShelfBelowAgent + half.y(), range.low, range.high)
                 : range.low;
      break;
    }
  }
  return range;
}

// Moves `local` (in `into`'s frame) to where the recorded bboxes (in seen scenes) show
// objects of `object`'s type come to rest: on a surface when put from where the agent
// stands (only the horizontal position counts), else at the receptacle's drop point; leaves
// it where the receptacle has no such point.
void toward_drop_point(const SimObject& into, const SimObject& object, Placement mode,
                       const AgentState& agent, const Vec3& half, const Vec3& room,
                       const VerticalRange& range, Vec3* local) {
  const OrientedBox& r = into.box;
  const std::string& type = object.type;
  const std::optional<Vec3> drop =
      mode == Placement::kOn ? surface_drop_point(into, type, agent) : drop_point(into, type);
  if (!drop) {
    return;
  }
  // A surface's point is where the object's edge nearest the agent lands (SurfaceDrop).
  const Vec3 facing = agent.forward();
  const Vec3 centre =
      mode == Placement::kOn
          ? Vec3(*drop + r.axes.transpose() * facing * object.box.half_extent_along(facing))
          : *drop;
  for (int k : {0, 2}) {
    (*local)[k] = std::clamp(centre[k], -room[k], room[k]);
  }
  if (mode == Placement::kIn) {
    local->y() = std::clamp(drop->y() + half.y(), range.low, range.high);
  }
}

// The point of the receptacle's room (horizontally within `room` of its middle, vertically
// in `range`, on a 13^3 grid) nearest `preferred` that the agent's camera sees: AI2-THOR
// only uses spawn points in view. `preferred` where none is.
Vec3 nearest_in_view(const World& world, const OrientedBox& r, const Vec3& preferred,
                     const Vec3& room, const VerticalRange& range) {
  const double low = range.low;
  const double high = range.high;
  Vec3 local = preferred;
  double best = 1e30;
  constexpr int kSteps = 12;
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= kSteps; ++j) {
      for (int k = 0; k <= kSteps; ++k) {
        const Vec3 f(2.0 * i / kSteps - 1.0, static_cast<double>(j) / kSteps,
                     2.0 * k / kSteps - 1.0);
        const Vec3 c(f.x() * room.x(), low + f.y() * (high - low), f.z() * room.z());
        const double d = (c - preferred).squaredNorm();
        if (d < best && world.in_camera_view(r.to_world(c))) {
          best = d;
          local = c;
        }
      }
    }
  }
  return local;
}
}  // namespace

bool places_inside(std::string_view receptacle_type) {
  return placement_of(receptacle_type) != Placement::kOn;
}

std::optional<Vec3> World::placement(int object, int receptacle) const {
  const SimObject& into = objects_[receptacle];
  const OrientedBox& r = into.box;
  const OrientedBox& o = objects_[object].box;
  // The object's extent along the receptacle's axes.
  const Vec3 half = o.extent_along(r.axes);
  const Placement mode = placement_of(into.type);
  // Object-specific receptacles (StoveBurner, CoffeeMachine, Toaster) snap what they accept
  // to their attach point: no fit test, centred on top.
  if (is_specific_receptacle(into.type)) {
    return r.to_world(Vec3(0.0, r.half_extents.y() + half.y(), 0.0));
  }
  // Fit, leniently: boxes over-approximate shapes and AI2-THOR tries rotations and tilts
  // (a fork stands in a cup), so only what goes into a closed container must not be
  // bigger than it.
  if (mode == Placement::kIn && o.volume() > r.volume()) {
    return std::nullopt;
  }
  // Nearest the agent on surfaces, as AI2-THOR tries the spawn points closest to it first.
  const Vec3 agent_local = r.to_local(Vec3(agent_.x, agent_.y, agent_.z));
  // How far the object's centre may go from the receptacle's, along each axis.
  const Vec3 room = (r.half_extents - half).cwiseMax(0.0);
  Vec3 local = Vec3::Zero();
  for (int k : {0, 2}) {
    local[k] = std::clamp(agent_local[k], -room[k], room[k]);
  }
  const VerticalRange range = rest_by_mode(into, mode, half, agent_local, agent_.y, &local);
  toward_drop_point(into, objects_[object], mode, agent_, half, room, range, &local);
  // Where the preferred point is out of view (the agent looks up at a fridge's top shelf),
  // the nearest point in view.
  if (!in_camera_view(r.to_world(local))) {
    local = nearest_in_view(*this, r, local, room, range);
  }
  // AI2-THOR skips a spawn point where the object would hit what already lies there.
  if (mode == Placement::kIn || mode == Placement::kBowl) {
    local = beside_what_lies_there(object, receptacle, local, half, room);
  }
  return r.to_world(local);
}

Vec3 World::beside_what_lies_there(int object, int container, const Vec3& preferred,
                                   const Vec3& half, const Vec3& room) const {
  const OrientedBox& r = objects_[container].box;
  // What lies in the container: centres and half extents in its frame.
  std::vector<std::pair<Vec3, Vec3>> lying;
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i) {
    if (objects_[i].parent == container && i != object && !objects_[i].is_sliced) {
      lying.emplace_back(r.to_local(objects_[i].box.center), objects_[i].box.extent_along(r.axes));
    }
  }
  // In a basin (a sink, a bowl, a pot) what lies there rests on its curved bottom a few
  // centimetres higher or lower, so there boxes collide by their horizontal extents alone.
  const bool basin = placement_of(objects_[container].type) == Placement::kBowl;
  const auto flat = [&](const std::pair<Vec3, Vec3>& other) {
    return basin && other.second.y() < kFlatHalfHeight;
  };
  // Per axis, how far apart the object at `c` and what lies there are (negative: overlap).
  const auto gap = [&](const Vec3& c, const std::pair<Vec3, Vec3>& other) -> Vec3 {
    return (c - other.first).cwiseAbs() - (half + other.second);
  };
  const auto collides = [&](const Vec3& c) {
    return std::any_of(lying.begin(), lying.end(), [&](const std::pair<Vec3, Vec3>& other) {
      const Vec3 g = gap(c, other);
      const double nearest = basin ? std::max(g.x(), g.z()) : g.maxCoeff();
      return !flat(other) && nearest < -kCollisionSlack;
    });
  };
  // Where the object goes, on top of the flat things under it there.
  const auto resting_at = [&](Vec3 c) {
    for (const auto& other : lying) {
      const Vec3 g = gap(c, other);
      if (flat(other) && std::max(g.x(), g.z()) < 0.0) {
        c.y() = std::max(c.y(), other.first.y() + other.second.y() + half.y());
      }
    }
    return c;
  };
  if (!collides(preferred)) {
    return resting_at(preferred);
  }
  // The agent's horizontal forward direction, in the container's frame.
  const Vec3 forward = r.axes.transpose() * agent_.forward();
  Vec3 best = preferred;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kFreePointSteps; ++i) {
    for (int k = 0; k <= kFreePointSteps; ++k) {
      const Vec3 c((2.0 * i / kFreePointSteps - 1.0) * room.x(), preferred.y(),
                   (2.0 * k / kFreePointSteps - 1.0) * room.z());
      const Vec3 d = c - preferred;
      const double depth = d.dot(forward);
      const double cost = d.squaredNorm() + (kDepthCost - 1.0) * depth * depth;
      if (cost < best_cost && !collides(c) && in_camera_view(r.to_world(c))) {
        best_cost = cost;
        best = c;
      }
    }
  }
  return resting_at(best);
}

StepResult World::put(int receptacle) {
  if (held_ < 0) {
    return StepResult::fail(FailureReason::kHandEmpty, "nothing in hand to put");
  }
  const SimObject& r = objects_[receptacle];
  const SimObject& h = objects_[held_];
  if (!r.flags.receptacle || receptacle == held_) {
    return StepResult::fail(FailureReason::kNotReceptacle, r.id + " is not a receptacle");
  }
  // ALFRED puts with forceAction, yet AI2-THOR still wants the receptacle in view.
  if (!is_visible(receptacle)) {
    return StepResult::fail(FailureReason::kNotVisible, explain_visibility(receptacle));
  }
  if (r.flags.openable && must_be_open_to_put(r.type) && !r.is_open) {
    return StepResult::fail(FailureReason::kReceptacleClosed, r.id + " must be open");
  }
  if (!receptacle_accepts(r.type, h.type)) {
    return StepResult::fail(FailureReason::kNotAccepted, r.id + " does not accept " + h.type);
  }
  // AI2-THOR places an object in the rotation of its receptacle's trigger box, whatever the
  // hand held: a slice put into an openable (a fridge, a microwave, a cabinet) stands with
  // its cut face towards the openable's front, which for fridges and microwaves is their
  // model's forward axis. The recorded bboxes of slices picked back out show it: a slice in
  // a fridge or a microwave looks as wide as tall, not edge-on.
  // (A slice's type ends in "Sliced"; an egg's cracked piece has no cut faces.)
  const bool slice = unsliced_type(h.type).size() != h.type.size();
  if (slice && r.front.squaredNorm() > 0.5) {
    turn_held_slice_to_face(r.front);
  }
  // What does not fit a container or basin as held is turned a quarter about the vertical
  // where that makes it fit: AI2-THOR tries turned placements, and a ladle held crosswise
  // over a narrow sink lies along it in ALFRED's frames.
  if (places_inside(r.type)) {
    const Vec3 half = h.box.extent_along(r.box.axes);
    const Vec3& room = r.box.half_extents;
    const bool fits = half.x() <= room.x() && half.z() <= room.z();
    const bool fits_turned = half.z() <= room.x() && half.x() <= room.z();
    if (!fits && fits_turned) {
      turn_held(90.0);
    }
  }
  const auto where = placement(held_, receptacle);
  if (!where) {
    return StepResult::fail(FailureReason::kDoesNotFit,
                            "No valid positions to place object found: " + h.id + " in " + r.id);
  }
  translate(held_, *where - objects_[held_].box.center);
  objects_[held_].parent = receptacle;
  held_ = -1;
  return StepResult::ok();
}

void World::translate(int index, const Vec3& offset) {
  objects_[index].box.center += offset;
  for (int c : contents(index)) {
    objects_[c].box.center += offset;
  }
}

StepResult World::open_close(int target, bool open) {
  SimObject& o = objects_[target];
  if (!o.flags.openable) {
    return StepResult::fail(FailureReason::kNotOpenable, o.id + " can't be opened or closed");
  }
  // ALFRED closes with forceAction: no visibility needed then.
  if (open && !is_visible(target)) {
    return StepResult::fail(FailureReason::kNotVisible, explain_visibility(target));
  }
  if (open && o.is_open) {
    return StepResult::fail(FailureReason::kAlreadyOpen, "Object already open");
  }
  if (!open && !o.is_open) {
    return StepResult::fail(FailureReason::kAlreadyClosed, "object already closed");
  }
  if (open && o.type == "Microwave" && o.is_toggled) {
    return StepResult::fail(FailureReason::kMustBeOff, "a Microwave that is on can't be opened");
  }
  o.is_open = open;
  // Drawers slide out (with what they hold) when opened, and back when closed.
  if (o.type == "Drawer" && !o.front.isZero()) {
    const double depth = 2.0 * o.box.half_extent_along(o.front);
    translate(target, (open ? 0.8 : -0.8) * depth * o.front);
  }
  // ALFRED: closing a Fridge cools what the (first) Fridge holds.
  if (!open && o.type == "Fridge") {
    for (int f = 0; f < static_cast<int>(objects_.size()); ++f) {
      if (objects_[f].type == "Fridge") {
        for (int c : contents(f)) {
          cooled_.insert(objects_[c].id);
        }
        break;
      }
    }
  }
  return StepResult::ok();
}

StepResult World::toggle(int target, bool on) {
  SimObject& o = objects_[target];
  if (!o.flags.toggleable) {
    return StepResult::fail(FailureReason::kNotToggleable, o.id + " can't be toggled");
  }
  if (!is_visible(target)) {
    return StepResult::fail(FailureReason::kNotVisible, explain_visibility(target));
  }
  if (on && o.is_toggled) {
    return StepResult::fail(FailureReason::kAlreadyOn,
                            "can't toggle object on if it's already on!");
  }
  if (!on && !o.is_toggled) {
    return StepResult::fail(FailureReason::kAlreadyOff,
                            "can't toggle object off if it's already off!");
  }
  if (on && o.type == "Microwave" && o.is_open) {
    return StepResult::fail(FailureReason::kMustBeClosed, "an open Microwave can't be turned on");
  }
  o.is_toggled = on;
  if (!on) {
    return StepResult::ok();
  }
  if (o.type == "Microwave") {
    // ALFRED heats what the first Microwave of the scene holds.
    for (int m = 0; m < static_cast<int>(objects_.size()); ++m) {
      if (objects_[m].type == "Microwave") {
        for (int c : contents(m)) {
          heated_.insert(objects_[c].id);
        }
        break;
      }
    }
  } else if (o.type == "Faucet") {
    // ALFRED cleans what the visible SinkBasin closest to the faucet holds.
    int best = -1;
    double best_distance = 1e30;
    for (int b = 0; b < static_cast<int>(objects_.size()); ++b) {
      if (objects_[b].type != "SinkBasin" || !is_visible(b)) {
        continue;
      }
      const double d = (objects_[b].box.center - o.box.center).norm();
      if (d < best_distance) {
        best_distance = d;
        best = b;
      }
    }
    if (best < 0) {
      return StepResult::fail(FailureReason::kNotVisible, "No closest SinkBasin found!");
    }
    for (int c : contents(best)) {
      cleaned_.insert(objects_[c].id);
    }
  }
  return StepResult::ok();
}

StepResult World::slice(int target) {
  if (held_ < 0 || objects_[held_].type.find("Knife") == std::string::npos) {
    return StepResult::fail(FailureReason::kNoKnife, "slicing needs a knife in hand");
  }
  if (target == held_) {
    return StepResult::fail(FailureReason::kNotVisible, "can't slice the held object");
  }
  if (!objects_[target].flags.sliceable) {
    return StepResult::fail(FailureReason::kNotSliceable, objects_[target].id + " can't be sliced");
  }
  if (objects_[target].is_sliced) {
    return StepResult::fail(FailureReason::kAlreadySliced, objects_[target].id + " is sliced");
  }
  if (!is_visible(target)) {
    return StepResult::fail(FailureReason::kNotVisible, explain_visibility(target));
  }
  // The whole stays (not physical any more); its slices take its place, in the row its
  // calibration gives, or else cut along its longer horizontal axis in order.
  SimObject whole = objects_[target];
  objects_[target].is_sliced = true;
  const int parent = whole.parent;
  objects_[target].parent = -1;
  const int count = std::max(1, slice_count(whole.type));
  const Vec3& h = whole.box.half_extents;
  SliceRow row;
  row.step[h.x() >= h.z() ? 0 : 2] = 2.0 / count;
  row.first = -row.step * (count - 1) / 2.0;
  if (whole.slice_row) {
    row = *whole.slice_row;
  }
  const int axis = std::fabs(row.step.x()) >= std::fabs(row.step.z()) ? 0 : 2;
  const std::string type = slice_type(whole.type);
  // AI2-THOR numbers an Egg's single cracked piece 0, slices from 1 as ALFRED's data shows.
  const int first = whole.type == "Egg" ? 0 : 1;
  for (int k = 0; k < count; ++k) {
    SimObject piece;
    piece.type = type;
    piece.id = whole.id + "|" + type + "_" + std::to_string(first + k);
    piece.flags.pickupable = true;
    piece.box = whole.box;
    piece.box.half_extents[axis] = std::max(std::fabs(row.step[axis]) * h[axis] / 2.0, kMinSlice);
    piece.box.center = whole.box.to_world((row.first + k * row.step).cwiseProduct(h));
    const int index = add_object(std::move(piece));
    objects_[index].parent = parent;
  }
  return StepResult::ok();
}

WorldSnapshot World::snapshot() const {
  WorldSnapshot s;
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i) {
    const SimObject& o = objects_[i];
    WorldObject w;
    w.object_id = o.id;
    w.object_type = o.type;
    w.pickupable = o.flags.pickupable;
    w.receptacle = o.flags.receptacle;
    w.toggleable = o.flags.toggleable;
    w.openable = o.flags.openable;
    w.sliceable = o.flags.sliceable;
    w.is_toggled = o.is_toggled;
    w.is_open = o.is_open;
    w.is_sliced = o.is_sliced;
    w.visible = is_visible(i);
    for (int c : contents(i)) {
      if (!objects_[c].is_sliced) {
        w.receptacle_object_ids.push_back(objects_[c].id);
      }
    }
    for (int p : ancestors(i)) {
      w.parent_receptacles.push_back(objects_[p].id);
    }
    s.objects.push_back(std::move(w));
  }
  if (held_ >= 0) {
    s.inventory.push_back(objects_[held_].id);
  }
  s.heated = heated_;
  s.cooled = cooled_;
  s.cleaned = cleaned_;
  return s;
}

std::string World::to_json() const {
  using nlohmann::json;
  json objects = json::array();
  for (int i = 0; i < static_cast<int>(objects_.size()); ++i) {
    const SimObject& o = objects_[i];
    objects.push_back(
        {{"objectId", o.id},
         {"objectType", o.type},
         {"static", o.is_static},
         {"center", {o.box.center.x(), o.box.center.y(), o.box.center.z()}},
         {"half_extents", {o.box.half_extents.x(), o.box.half_extents.y(), o.box.half_extents.z()}},
         {"pickupable", o.flags.pickupable},
         {"receptacle", o.flags.receptacle},
         {"openable", o.flags.openable},
         {"toggleable", o.flags.toggleable},
         {"sliceable", o.flags.sliceable},
         {"isOpen", o.is_open},
         {"isToggled", o.is_toggled},
         {"isSliced", o.is_sliced},
         {"visible", is_visible(i)},
         {"parentReceptacle", o.parent >= 0 ? json(objects_[o.parent].id) : json()}});
  }
  const json agent = {{"x", agent_.x},
                      {"y", agent_.y},
                      {"z", agent_.z},
                      {"rotation", agent_.rotation},
                      {"horizon", agent_.horizon}};
  const json state = {{"agent", agent},
                      {"inventory", held_ >= 0 ? json::array({objects_[held_].id}) : json::array()},
                      {"heated", heated_},
                      {"cooled", cooled_},
                      {"cleaned", cleaned_},
                      {"objects", objects}};
  return state.dump(1);
}

}  // namespace hlsm
