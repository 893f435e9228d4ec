#pragma once
// A small hand-built kitchen for the simulator's tests, in AI2-THOR's frame (y up; rotation
// 0 faces +z, 90 faces +x). The agent stands at the origin (y 0.9, camera at 1.575) and
// sees, at horizon 30:
//   facing +z (0):   a CounterTop with an Apple, a Plate holding a Potato, a Knife, a
//                    ButterKnife, a Pot and a StoveBurner on it;
//   facing +x (90):  a closed Fridge holding a Tomato;
//   facing -z (180): a SinkBasin holding a Cup, its Faucet, and a closed Cabinet below;
//   facing -x (270): a closed, off Microwave holding a Mug.
// Navigable cells: the origin and its four neighbours.

#include <cstdio>
#include <string>

#include "hlsm/core/geometry.h"
#include "hlsm/sim/scene/scene_asset.h"
#include "hlsm/sim/world/world.h"

namespace hlsm::testing {

// ALFRED's objectId of an object of `type` at `p`: "Apple|+00.15|+00.95|+00.90".
inline std::string thor_id(const std::string& type, double x, double y, double z) {
  char text[64];
  std::snprintf(text, sizeof(text), "|%+06.2f|%+06.2f|%+06.2f", x, y, z);
  return type + text;
}

// Statics.
inline const std::string kCounter = thor_id("CounterTop", 0.0, 0.9, 1.0);
inline const std::string kStoveBurner = thor_id("StoveBurner", -0.4, 0.92, 1.1);
inline const std::string kFridge = thor_id("Fridge", 1.1, 0.0, 0.0);
inline const std::string kSink = thor_id("Sink", 0.0, 0.9, -1.0);
inline const std::string kSinkBasin = kSink + "|SinkBasin";
inline const std::string kFaucet = thor_id("Faucet", 0.0, 1.05, -1.3);
inline const std::string kCabinet = thor_id("Cabinet", 0.0, 0.35, -1.0);
inline const std::string kMicrowave = thor_id("Microwave", -1.0, 1.05, 0.0);
// Movables.
inline const std::string kApple = thor_id("Apple", 0.15, 0.95, 0.9);
inline const std::string kPlate = thor_id("Plate", -0.15, 0.91, 0.9);
inline const std::string kPotato = thor_id("Potato", -0.15, 0.96, 0.9);
inline const std::string kKnife = thor_id("Knife", 0.4, 0.91, 0.85);
inline const std::string kButterKnife = thor_id("ButterKnife", 0.3, 0.91, 0.75);
inline const std::string kPot = thor_id("Pot", -0.4, 0.98, 0.8);
inline const std::string kTomato = thor_id("Tomato", 1.0, 1.0, 0.0);
inline const std::string kCup = thor_id("Cup", 0.0, 0.75, -1.0);
inline const std::string kMug = thor_id("Mug", -1.0, 1.0, 0.0);

struct Flags {
  bool pickupable = false;
  bool receptacle = false;
  bool openable = false;
  bool toggleable = false;
  bool sliceable = false;
  operator ObjectFlags() const {
    ObjectFlags f;
    f.pickupable = pickupable;
    f.receptacle = receptacle;
    f.openable = openable;
    f.toggleable = toggleable;
    f.sliceable = sliceable;
    return f;
  }
};
inline ObjectFlags receptacle_flags() {
  return Flags{false, true};
}
inline ObjectFlags openable_receptacle_flags() {
  return Flags{false, true, true};
}
inline ObjectFlags pickupable_flags() {
  return Flags{true};
}

inline StaticObject make_static(const std::string& id, const Vec3& center, const Vec3& half,
                                const ObjectFlags& flags, const Vec3& front = Vec3::Zero()) {
  StaticObject s;
  s.object_id = id;
  s.object_type = id.substr(0, id.find('|'));
  if (id.size() > 10 && id.compare(id.size() - 10, 10, "|SinkBasin") == 0) {
    s.object_type = "SinkBasin";
  }
  s.source_id = s.object_type + "_test";
  s.match = IdMatch::kExact;
  s.box = OrientedBox::axis_aligned(center, half);
  s.flags = flags;
  s.front = front;
  return s;
}

inline SimObject make_movable(const std::string& id, const Vec3& center, const Vec3& half,
                              const ObjectFlags& flags) {
  SimObject o;
  o.id = id;
  o.type = id.substr(0, id.find('|'));
  o.flags = flags;
  o.box = OrientedBox::axis_aligned(center, half);
  return o;
}

// The kitchen's static objects and grid.
inline SceneAsset kitchen_asset() {
  SceneAsset a;
  a.floor_plan = "FloorPlan7";
  a.scene_num = 7;
  a.room_type = RoomType::kKitchen;
  a.input_stamp = "teststamp";
  a.floor_y = 0.0;
  a.ceiling_y = 2.5;
  a.objects.push_back(
      make_static(kCounter, {0.0, 0.45, 1.0}, {0.6, 0.45, 0.3}, receptacle_flags()));
  a.objects.push_back(
      make_static(kStoveBurner, {-0.4, 0.92, 1.1}, {0.1, 0.02, 0.1}, receptacle_flags()));
  a.objects.push_back(make_static(kFridge, {1.1, 0.9, 0.0}, {0.35, 0.9, 0.35},
                                  openable_receptacle_flags(), {-1.0, 0.0, 0.0}));
  a.objects.push_back(
      make_static(kSinkBasin, {0.0, 0.8, -1.0}, {0.3, 0.1, 0.25}, receptacle_flags()));
  a.objects.push_back(
      make_static(kFaucet, {0.0, 1.05, -1.3}, {0.05, 0.1, 0.05}, Flags{false, false, false, true}));
  a.objects.push_back(make_static(kCabinet, {0.0, 0.35, -1.0}, {0.3, 0.35, 0.25},
                                  openable_receptacle_flags(), {0.0, 0.0, 1.0}));
  a.objects.push_back(make_static(kMicrowave, {-1.0, 1.05, 0.0}, {0.25, 0.15, 0.2},
                                  Flags{false, true, true, true}, {1.0, 0.0, 0.0}));
  a.navigable = {{-1, 0}, {0, -1}, {0, 0}, {0, 1}, {1, 0}};
  a.walls = {{-0.375, -0.375, -0.375, 0.375}, {0.375, 0.375, 0.625, 0.375}};
  MovableReference apple;
  apple.object_type = "Apple";
  apple.position = {0.15, 0.9, 0.9};
  apple.half_extents = {0.05, 0.05, 0.05};
  apple.pivot_to_center = {0.0, 0.05, 0.0};
  apple.flags = Flags{true, false, false, false, true};
  a.movables.push_back(apple);
  return a;
}

// Adds the kitchen's movable objects, each in or on its receptacle.
inline void add_kitchen_movables(World* world) {
  const auto add = [&](const std::string& id, const Vec3& center, const Vec3& half,
                       const ObjectFlags& flags, const std::string& parent) {
    const int index = world->add_object(make_movable(id, center, half, flags));
    world->set_parent(index, world->find(parent));
    return index;
  };
  add(kApple, {0.15, 0.95, 0.9}, {0.05, 0.05, 0.05}, Flags{true, false, false, false, true},
      kCounter);
  add(kPlate, {-0.15, 0.91, 0.9}, {0.1, 0.01, 0.1}, Flags{true, true}, kCounter);
  add(kPotato, {-0.15, 0.96, 0.9}, {0.04, 0.04, 0.04}, Flags{true, false, false, false, true},
      kPlate);
  add(kKnife, {0.4, 0.91, 0.85}, {0.1, 0.01, 0.02}, pickupable_flags(), kCounter);
  add(kButterKnife, {0.3, 0.91, 0.75}, {0.08, 0.01, 0.02}, pickupable_flags(), kCounter);
  add(kPot, {-0.4, 0.98, 0.8}, {0.1, 0.08, 0.1}, Flags{true, true}, kCounter);
  add(kTomato, {1.0, 1.0, 0.0}, {0.05, 0.05, 0.05}, Flags{true, false, false, false, true},
      kFridge);
  add(kCup, {0.0, 0.75, -1.0}, {0.04, 0.05, 0.04}, Flags{true, true}, kSinkBasin);
  add(kMug, {-1.0, 1.0, 0.0}, {0.04, 0.05, 0.04}, Flags{true, true}, kMicrowave);
}

// The agent at the origin, standing, facing `rotation`, looking `horizon` degrees down.
inline AgentState agent_at(int rotation = 0, int horizon = 30, double x = 0.0, double z = 0.0) {
  AgentState agent;
  agent.x = x;
  agent.y = 0.9;
  agent.z = z;
  agent.rotation = rotation;
  agent.horizon = horizon;
  return agent;
}

}  // namespace hlsm::testing
