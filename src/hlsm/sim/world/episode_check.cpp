#include "hlsm/sim/world/episode_check.h"

#include <algorithm>
#include <set>

#include "hlsm/sim/world/episode_setup.h"

namespace hlsm {

namespace {

// What rests on the floor has no receptacle.
constexpr double kOnTheFloor = 0.05;

}  // namespace

std::vector<std::string> episode_setup_problems(const SceneAsset& asset, const Scene& scene,
                                                const World& world) {
  std::vector<std::string> problems;
  const AgentState& agent = world.agent();
  if (!world.navigable(agent.cell_x(), agent.cell_z())) {
    problems.emplace_back("the agent starts on a cell that is not navigable");
  }
  for (const ObjectPose& pose : scene.object_poses) {
    const Vec3 at(pose.position.x, pose.position.y, pose.position.z);
    if (nearest_movable(asset, pose.object_type(), at) == nullptr) {
      problems.push_back(pose.object_type() + " has no shape in the scene's metadata");
    }
  }
  for (const SimObject& o : world.objects()) {
    if (!o.is_static && o.parent < 0 && o.box.min_y() > asset.floor_y + kOnTheFloor) {
      problems.push_back(o.id + " starts in or on nothing above the floor");
    }
  }
  for (const ObjectToggle& toggle : scene.object_toggles) {
    const auto& objects = world.objects();
    if (std::none_of(objects.begin(), objects.end(),
                     [&](const SimObject& o) { return o.type == toggle.object_type; })) {
      problems.push_back("a toggle names " + toggle.object_type + ", which the scene lacks");
    }
  }
  return problems;
}

ContainmentCheck check_containment(const World& world, const Trajectory& t) {
  ContainmentCheck check;
  // Only an object's first pickup tells where it starts: a later one names where the
  // expert had put it.
  std::set<std::string> picked;
  for (const HighPddl& h : t.high_pddl) {
    const PlannerAction& p = h.planner_action;
    if (p.action != "PickupObject" || !p.coordinate_receptacle_object || p.object_id.empty() ||
        !picked.insert(p.object_id).second) {
      continue;
    }
    const int object = world.resolve(p.object_id);
    if (object < 0 || world.objects()[object].is_static) {
      continue;
    }
    ++check.checked;
    const int parent = world.objects()[object].parent;
    const std::string& wanted = p.coordinate_receptacle_object->type;
    const std::string got = parent >= 0 ? world.objects()[parent].type : "nothing";
    if (got == wanted) {
      ++check.agreed;
    } else {
      std::string line = world.objects()[object].id;
      line += ": " + got + " vs " + wanted;
      check.disagreements.push_back(std::move(line));
    }
  }
  return check;
}

}  // namespace hlsm
