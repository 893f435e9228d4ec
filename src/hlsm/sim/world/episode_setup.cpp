#include "hlsm/sim/world/episode_setup.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "hlsm/core/error.h"
#include "hlsm/core/object_id.h"
#include "hlsm/core/ontology.h"
#include "hlsm/sim/scene/receptacle_rules.h"

namespace hlsm {

namespace {

// Flags of a movable type the metadata has no reference for, from ALFRED's constants.
ObjectFlags default_flags(const std::string& type) {
  ObjectFlags f;
  f.pickupable = true;
  const auto& movable = affordance_classes();
  const int cls = class_index(type);
  f.receptacle = std::find(movable.receptacle.begin(), movable.receptacle.end(), cls) !=
                 movable.receptacle.end();
  f.openable = type == "Box" || type == "Laptop";
  f.sliceable = slice_count(type) > 0;
  return f;
}

// The receptacle an object starts in or on: the smallest receptacle box that holds the
// bottom of the object, its centre or its lowest corner (a fork leans in a cup), with a
// little slack above for things resting on a surface.
int initial_parent(const World& world, int index) {
  const SimObject& o = world.objects()[index];
  const auto bounds = o.box.bounds();
  const auto corners = o.box.corners();
  const Vec3 lowest = *std::min_element(corners.begin(), corners.end(),
                                        [](const Vec3& a, const Vec3& b) { return a.y() < b.y(); });
  const std::array<Vec3, 2> probes = {
      Vec3(o.box.center.x(), bounds[0].y() + 0.01, o.box.center.z()),
      Vec3(lowest.x(), lowest.y() + 0.01, lowest.z())};
  int best = -1;
  double best_volume = 1e30;
  for (int r = 0; r < static_cast<int>(world.objects().size()); ++r) {
    const SimObject& c = world.objects()[r];
    if (r == index || !c.flags.receptacle || c.parent == index) {
      continue;
    }
    for (const Vec3& probe : probes) {
      const Vec3 local = c.box.to_local(probe);
      const bool inside_footprint = std::fabs(local.x()) <= c.box.half_extents.x() + 0.02 &&
                                    std::fabs(local.z()) <= c.box.half_extents.z() + 0.02;
      // Closed containers hold what is inside their box; anything else also what rests
      // on its top.
      const double above = hides_contents(c.type) ? -0.01 : 0.05;
      const bool at_height = local.y() >= -c.box.half_extents.y() - 0.02 &&
                             local.y() <= c.box.half_extents.y() + above;
      // What a closed container holds lies inside it, not only its bottom or a corner.
      const bool holds = !hides_contents(c.type) || c.box.contains(o.box.center, 0.0);
      if (inside_footprint && at_height && holds && c.box.volume() < best_volume) {
        best_volume = c.box.volume();
        best = r;
      }
    }
  }
  return best;
}

// Counters and tables whose metadata box reaches above their surface (a taller part, a
// backsplash) are lowered to where the objects standing on them are: the recorded poses
// say where the surface is. An object stands on a surface if its centre is over the
// surface's footprint and its bottom within 15 cm below the box's top.
void calibrate_surfaces(World* world, const std::vector<int>& movables) {
  for (int s = 0; s < static_cast<int>(world->objects().size()); ++s) {
    const SimObject& surface = world->objects()[s];
    if (!surface.is_static || !is_surface_type(surface.type) || !surface.box.upright()) {
      continue;
    }
    const double box_top = surface.box.max_y();
    double top = box_top;
    for (int m : movables) {
      const SimObject& o = world->objects()[m];
      const Vec3 local = surface.box.to_local(o.box.center);
      const double bottom = o.box.min_y();
      if (std::fabs(local.x()) <= surface.box.half_extents.x() &&
          std::fabs(local.z()) <= surface.box.half_extents.z() && bottom < top &&
          bottom > box_top - 0.15 && bottom > surface.box.min_y() + 0.005) {
        // (Objects below the surface's box, in a sink cut into a counter, say, are not on it.)
        top = bottom;
      }
    }
    if (top < box_top - 0.002) {
      SimObject& r = world->mutable_object(s);
      const double lower = box_top - top;
      r.box.center.y() -= lower / 2.0;
      r.box.half_extents.y() -= lower / 2.0;
    }
  }
}

// Beds, sofas, armchairs and chairs: their metadata box reaches up to the headboard or backrest,
// so what lies on them is inside it and the box would hide it. Their top is lowered to the
// lowest bottom of the objects that start on them, where the mattress or seat is.
bool is_seat_type(std::string_view type) {
  return type == "Bed" || type == "Sofa" || type == "ArmChair" || type == "Chair";
}

// Objects at most kMaxSettle into the top of what they stand on are lifted onto it, kSettleGap
// above it; those of a type that settles (MovableReference::settles) floating at most
// kMaxSettleDown above it are lowered onto it (higher, they lie on something else).
constexpr double kMaxSettle = 0.03;
constexpr double kMaxSettleDown = 0.05;
constexpr double kSettleGap = 0.001;

// A chair's box reaches up to its backrest; with nothing on it, its seat is taken this high.
constexpr double kChairSeatHeight = 0.48;

void calibrate_seats(World* world, const std::vector<int>& movables) {
  for (int s = 0; s < static_cast<int>(world->objects().size()); ++s) {
    const SimObject& seat = world->objects()[s];
    if (!seat.is_static || !is_seat_type(seat.type) || !seat.box.upright()) {
      continue;
    }
    const double box_top = seat.box.max_y();
    double top =
        seat.type == "Chair" ? std::min(box_top, seat.box.min_y() + kChairSeatHeight) : box_top;
    for (int m : movables) {
      const SimObject& o = world->objects()[m];
      if (o.parent == s) {
        top = std::min(top, std::max(o.box.min_y(), seat.box.min_y() + 0.1));
      }
    }
    if (top < box_top - 0.02) {
      SimObject& r = world->mutable_object(s);
      const double lower = box_top - top;
      r.box.center.y() -= lower / 2.0;
      r.box.half_extents.y() -= lower / 2.0;
    }
  }
}

// What stands on a flat receptacle whose box reaches a hair above its bottom (a pan on a
// burner, a few millimetres into it) rests on top of it, or the receptacle's top face would
// show through its bottom; what floats over it and `settles` comes down onto it.
void settle_on_supports(World* world, const std::vector<int>& movables,
                        const std::vector<bool>& settles) {
  for (std::size_t k = 0; k < movables.size(); ++k) {
    const int m = movables[k];
    const SimObject& o = world->objects()[m];
    if (o.parent < 0 || !world->objects()[o.parent].is_static ||
        places_inside(world->objects()[o.parent].type)) {
      continue;
    }
    const double top = world->objects()[o.parent].box.max_y();
    const double sunk = top - o.box.min_y();
    if ((sunk > 0.0 && sunk < kMaxSettle) || (settles[k] && sunk < 0.0 && sunk > -kMaxSettleDown)) {
      world->mutable_object(m).box.center.y() += sunk + kSettleGap;
    }
  }
}

}  // namespace

const MovableReference* nearest_movable(const SceneAsset& asset, const std::string& type,
                                        const Vec3& position) {
  const MovableReference* ref = nullptr;
  double best = 1e30;
  for (const MovableReference& m : asset.movables) {
    const double d = (m.position - position).squaredNorm();
    if (m.object_type == type && d < best) {
      best = d;
      ref = &m;
    }
  }
  return ref;
}

OrientedBox posed_box(const MovableReference& ref, const Vec3& position, const Mat3& rotation) {
  OrientedBox box;
  box.half_extents = ref.half_extents;
  box.axes = rotation * ref.local_axes;
  box.center = position + rotation * ref.pivot_to_center;
  return box;
}

World make_episode_world(const SceneAsset& asset, const Trajectory& t) {
  if (t.scene.floor_plan != asset.floor_plan) {
    throw Error("trajectory " + t.path.string() + " is in " + t.scene.floor_plan +
                ", not in the scene " + asset.floor_plan);
  }
  return make_episode_world(asset, t.scene);
}

World make_episode_world(const SceneAsset& asset, const Scene& scene) {
  if (scene.floor_plan != asset.floor_plan) {
    throw Error("an episode of " + scene.floor_plan + " cannot start in the scene " +
                asset.floor_plan);
  }
  World world(asset);

  // Movable objects at their recorded poses, with the size and flags of the nearest
  // metadata object of their type, and the id ALFRED formats from the pose.
  std::vector<int> movables;
  std::vector<bool> settles;
  for (const ObjectPose& pose : scene.object_poses) {
    const std::string type = pose.object_type();
    const Vec3 position(pose.position.x, pose.position.y, pose.position.z);
    const MovableReference* ref = nearest_movable(asset, type, position);
    SimObject o;
    o.type = type;
    const Mat3 rotation = euler_rotation(Vec3(pose.rotation.x, pose.rotation.y, pose.rotation.z));
    if (ref != nullptr) {
      o.flags = ref->flags;
      o.is_open = ref->is_open;
      o.is_toggled = ref->is_toggled;
      o.slice_row = ref->slice_row;
      o.box = posed_box(*ref, position, rotation);
    } else {
      o.flags = default_flags(type);
      o.box = OrientedBox::axis_aligned(position + Vec3(0, 0.05, 0), Vec3(0.05, 0.05, 0.05));
      o.box.axes = rotation;
    }
    o.id = format_object_id(type, position.x(), position.y(), position.z());
    movables.push_back(world.add_object(std::move(o)));
    settles.push_back(ref != nullptr && ref->settles);
  }
  for (const ObjectToggle& toggle : scene.object_toggles) {
    for (int i = 0; i < static_cast<int>(world.objects().size()); ++i) {
      if (world.objects()[i].type == toggle.object_type) {
        world.mutable_object(i).is_toggled = toggle.is_on;
      }
    }
  }
  // What each movable starts in or on, from the poses and the receptacles' geometry.
  for (int m : movables) {
    world.set_parent(m, initial_parent(world, m));
  }
  calibrate_surfaces(&world, movables);
  calibrate_seats(&world, movables);
  settle_on_supports(&world, movables, settles);

  AgentState agent;
  agent.x = scene.init_action.x;
  agent.y = scene.init_action.y;
  agent.z = scene.init_action.z;
  agent.rotation = ((scene.init_action.rotation % 360) + 360) % 360;
  agent.horizon = scene.init_action.horizon;
  world.set_agent(agent);
  return world;
}

}  // namespace hlsm
