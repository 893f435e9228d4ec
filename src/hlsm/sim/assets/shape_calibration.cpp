#include "hlsm/sim/assets/shape_calibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <tuple>

#include <nlohmann/json.hpp>

#include "hlsm/core/object_id.h"
#include "hlsm/core/ontology.h"
#include "hlsm/core/rle_mask.h"
#include "hlsm/sim/assets/bbox_geometry.h"
#include "hlsm/sim/assets/calibration_support.h"
#include "hlsm/sim/render/mesh.h"
#include "hlsm/sim/replay/expert_replay.h"
#include "hlsm/sim/scene/receptacle_rules.h"
#include "hlsm/sim/world/episode_setup.h"

namespace hlsm {

std::map<std::string, std::array<double, 4>> ShapeCalibration::moves() const {
  std::map<std::string, std::array<double, 4>> out;
  for (const auto& [type, fit] : by_type) {
    if (fit.moved()) {
      out[type] = {fit.reach, fit.lift, fit.girth, fit.stature};
    }
  }
  return out;
}

Vec3 slimmed(const Vec3& half_extents, double girth) {
  int longest = 0;
  half_extents.maxCoeff(&longest);
  Vec3 out = half_extents * girth;
  out[longest] = half_extents[longest];
  return out;
}

OrientedBox statured(const OrientedBox& box, double stature) {
  int up = 0;
  box.axes.row(1).cwiseAbs().maxCoeff(&up);
  OrientedBox out = box;
  const double lowered = (1.0 - stature) * box.half_extents[up];
  out.half_extents[up] = stature * box.half_extents[up];
  out.center -= box.axes.col(up) * (box.axes(1, up) >= 0.0 ? lowered : -lowered);
  return out;
}

std::map<std::string, int> ShapeCalibration::turns() const {
  std::map<std::string, int> out;
  for (const auto& [type, fit] : by_type) {
    if (fit.quarter_turns != 0) {
      out[type] = fit.quarter_turns;
    }
  }
  return out;
}

std::string ShapeCalibration::to_json() const {
  nlohmann::json types = nlohmann::json::object();
  for (const auto& [type, fit] : by_type) {
    types[type] = {{"samples", fit.samples},
                   {"mean_bbox_iou_by_quarter_turn", fit.mean_iou},
                   {"quarter_turns", fit.quarter_turns},
                   {"reach", fit.reach},
                   {"lift", fit.lift},
                   {"girth", fit.girth},
                   {"stature", fit.stature},
                   {"mean_bbox_iou_turned_and_moved", fit.mean_iou_moved}};
  }
  // A fit's report, kept as JSON text (empty: nothing was fitted).
  const auto report = [](const std::string& text) {
    return text.empty() ? nlohmann::json::object() : nlohmann::json::parse(text);
  };
  const auto fits = [](const std::map<std::string, BboxFit>& m) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [type, fit] : m) {
      j[type] = {{"samples", fit.samples}, {"mean_bbox_iou", fit.mean_iou}};
    }
    return j;
  };
  nlohmann::json rims = nlohmann::json::object();
  for (const auto& [type, rim] : basin_rims) {
    rims[type] = {{"samples", rim.samples},
                  {"mean_bbox_iou_before", rim.mean_iou_before},
                  {"mean_bbox_iou", rim.mean_iou},
                  {"lowered", rim.lowered}};
  }
  return nlohmann::json{{"movable_shapes", types},
                        {"untouched_bbox_iou", fits(untouched)},
                        {"placed_bbox_iou", fits(placed)},
                        {"drop_points", drop_points},
                        {"typed_drop_points", typed_drop_points},
                        {"surface_drops", surface_drops},
                        {"scene_turns", report(scene_turns)},
                        {"basin_rims", rims},
                        {"slice_rows", report(slice_rows)},
                        {"scene_slice_turns", report(scene_slice_turns)},
                        {"floating_types", report(floating_types)},
                        {"min_samples", kMinCalibrationSamples},
                        {"min_iou_gain", kMinIouGain}}
      .dump(1);
}

void move_movables(SceneAsset* asset, const std::map<std::string, std::array<double, 4>>& moves) {
  for (MovableReference& m : asset->movables) {
    if (const auto it = moves.find(m.object_type); it != moves.end()) {
      m.pivot_to_center.x() *= it->second[0];
      m.pivot_to_center.z() *= it->second[0];
      m.pivot_to_center.y() += it->second[1];
      m.half_extents = slimmed(m.half_extents, it->second[2]);
      // The height in the reference's own frame, whose axes are yaw-only turns of the box's.
      OrientedBox own;
      own.center = m.pivot_to_center;
      own.axes = m.local_axes;
      own.half_extents = m.half_extents;
      own = statured(own, it->second[3]);
      m.pivot_to_center = own.center;
      m.half_extents = own.half_extents;
    }
  }
}

void turn_movables(SceneAsset* asset, const std::map<std::string, int>& quarter_turns) {
  for (MovableReference& m : asset->movables) {
    const auto it = quarter_turns.find(m.object_type);
    if (it == quarter_turns.end() || it->second % 4 == 0) {
      continue;
    }
    const Mat3 turn = yaw_rotation(90.0 * it->second);
    m.pivot_to_center = turn * m.pivot_to_center;
    m.local_axes = turn * m.local_axes;
  }
}

namespace {

constexpr double kMinLocatedIou = 0.5;
constexpr double kDropSampleSlack = 0.05;  // how far outside its receptacle a sample may lie

// Slices turn in the hand and lie as they fall: their box does not tell their depth.
bool is_slice(const std::string& id) {
  const auto parsed = try_parse_object_id(id);
  return parsed && parsed->is_slice();
}

bool is_round(const std::string& type) {
  return type == "Apple" || type == "Tomato" || type == "Egg" || type == "Potato";
}

// Where a round object of box `box` is, in the world, from its bbox in the agent's camera:
// the ray through its centre, at the depth its apparent size gives. Nullopt where the
// image's side borders, or both its top and bottom, cut the bbox.
std::optional<Vec3> located_from_bbox(const OrientedBox& box, const AgentState& agent,
                                      const AlfredBbox& b) {
  // A round object as wide as it is tall: where the image's top or bottom border cuts its
  // bbox (a fridge's top shelf), its width still gives its size and its other edge where
  // its centre is.
  const bool cut_left = b[0] <= 0;
  const bool cut_right = b[2] >= kFrameWidth - 1;
  const bool cut_top = b[1] <= 1;
  const bool cut_bottom = b[3] >= kFrameHeight;
  if (cut_left || cut_right || (cut_top && cut_bottom)) {
    return std::nullopt;
  }
  const double pixels = b[2] - b[0] + 1;
  auto [u, v] = bbox_centre(b);
  if (cut_top) {
    v = b[3] - pixels / 2.0;
  } else if (cut_bottom) {
    v = b[1] - 1 + pixels / 2.0;
  }
  const CentreRay r = ray_through(agent, u, v);
  const double size = cut_top || cut_bottom ? pixels : std::max(pixels, b[3] - b[1] + 1.0);
  const double depth = focal() * 2.0 * box.half_extents.maxCoeff() / size;
  return r.eye + depth * r.ray;
}

// The pixels an object's centre may project to, given its bbox: the bbox's centre or,
// where one border of the image cuts the bbox (its centre is not the object's), the points
// of the bbox's middle line from its uncut edge to kMaxCutOff pixels beyond that border, in
// kCutStep steps; none where two borders do.
constexpr double kMaxCutOff = 150.0;
constexpr double kCutStep = 2.0;

std::vector<std::array<double, 2>> candidate_centres(const AlfredBbox& b) {
  const bool cut[4] = {b[0] <= 0, b[1] <= 1, b[2] >= kFrameWidth - 1, b[3] >= kFrameHeight};
  if (cut[0] + cut[1] + cut[2] + cut[3] > 1) {
    return {};
  }
  const std::array<double, 2> centre = bbox_centre(b);
  const double u = centre[0];
  const double v = centre[1];
  std::vector<std::array<double, 2>> centres = {{u, v}};
  // The range of the centre's column or row: from the uncut edge out past the border.
  const auto beyond = [&](double from, double to, bool column) {
    for (double c = from; c <= to; c += kCutStep) {
      centres.push_back(column ? std::array<double, 2>{c, v} : std::array<double, 2>{u, c});
    }
  };
  if (cut[0]) {
    beyond(-kMaxCutOff, b[2] + 1.0, true);
  } else if (cut[2]) {
    beyond(b[0], kFrameWidth + kMaxCutOff, true);
  } else if (cut[1]) {
    beyond(-kMaxCutOff, b[3], false);
  } else if (cut[3]) {
    beyond(b[1] - 1.0, kFrameHeight + kMaxCutOff, false);
  }
  return centres;
}

using Depths = std::function<std::vector<double>(const CentreRay&)>;
using BboxIouOf = double (*)(const OrientedBox&, const AgentState&, const AlfredBbox&);

// Where, at the depths `depths` gives along a ray through each of `centres`, the box moved
// there projects most like the bbox by `iou_of`; nullopt where none gives a bbox IoU of
// kMinLocatedIou.
std::optional<Vec3> best_projected(const OrientedBox& box, const AgentState& agent,
                                   const AlfredBbox& b,
                                   const std::vector<std::array<double, 2>>& centres,
                                   const Depths& depths, BboxIouOf iou_of) {
  double best = kMinLocatedIou;
  std::optional<Vec3> at;
  for (const auto& [cu, cv] : centres) {
    const CentreRay r = ray_through(agent, cu, cv);
    for (double depth : depths(r)) {
      OrientedBox moved = box;
      moved.center = r.eye + depth * r.ray;
      const double iou = iou_of(moved, agent, b);
      if (iou > best) {
        best = iou;
        at = moved.center;
      }
    }
  }
  return at;
}

// The depth along the ray is free: the box's extents decide it.
std::optional<Vec3> located_by_projection(const OrientedBox& box, const AgentState& agent,
                                          const AlfredBbox& b) {
  const Depths any = [](const CentreRay& /*ray*/) {
    std::vector<double> depths;
    for (double depth = 0.3; depth <= 2.5; depth += 0.01) {
      depths.push_back(depth);
    }
    return depths;
  };
  return best_projected(box, agent, b, candidate_centres(b), any, projected_bbox_iou);
}

// The box's centre held at height `y`: where the ray meets that plane.
Depths on_plane(double y) {
  return [y](const CentreRay& r) {
    const double depth = std::abs(r.ray.y()) < 1e-6 ? -1.0 : (y - r.eye.y()) / r.ray.y();
    return depth > 0.0 ? std::vector<double>{depth} : std::vector<double>{};
  };
}

std::optional<Vec3> located_on_plane(const OrientedBox& box, double y, const AgentState& agent,
                                     const AlfredBbox& b) {
  return best_projected(box, agent, b, candidate_centres(b), on_plane(y), projected_bbox_iou);
}

// A bbox that is a thin line (hidden_below) shows the object's top and sides, and an edge
// in front of it hides the rest: its centre projects somewhere on the bbox's middle column
// from its top row down to kMaxCutOff pixels below its bottom, in kHiddenRowStep steps.
constexpr double kHiddenRowStep = 1.0;

std::optional<Vec3> located_on_plane_hidden_below(const OrientedBox& box, double y,
                                                  const AgentState& agent, const AlfredBbox& b) {
  if (!hidden_below(b)) {
    return std::nullopt;
  }
  const double u = bbox_centre(b)[0];
  std::vector<std::array<double, 2>> centres;
  for (double v = b[1]; v <= b[3] + kMaxCutOff; v += kHiddenRowStep) {
    centres.push_back({u, v});
  }
  return best_projected(box, agent, b, centres, on_plane(y), projected_bbox_iou_hidden_below);
}

// Where an object the expert put in `receptacle` lies (its box's centre), from its bbox
// at the next interaction with it: in a basin on the plane of its floor, and for a slice
// in a fridge where its box on the plane it was put at projects like the bbox (the shelf the
// placement chose tells its depth, its box alone does not), or, where the bbox is a line
// over a shelf's edge, like its top and sides; else, for round objects, at the depth
// their apparent size gives, and for other objects but slices at the depth their
// projection gives; nullopt where none tells.
std::optional<Vec3> locate_put_object(const SimObject& object, const SimObject& receptacle,
                                      const AgentState& agent, const AlfredBbox& bbox) {
  const double y = object.box.center.y();
  if (is_basin_type(receptacle.type)) {
    // On the basin's floor even where the placement laid it on cutlery: where a drop point
    // puts things is the replay's to decide, the sample's plane is the floor's.
    const OrientedBox& r = receptacle.box;
    const double rest = -r.half_extents.y() + object.box.extent_along(r.axes).y();
    return on_plane_from_bbox(r.to_world(Vec3(0.0, rest, 0.0)).y(), agent, bbox);
  }
  if (is_round(object.type)) {
    return located_from_bbox(object.box, agent, bbox);
  }
  if (is_slice(object.id)) {
    if (receptacle.type != "Fridge") {
      return std::nullopt;
    }
    const std::optional<Vec3> at = located_on_plane(object.box, y, agent, bbox);
    return at ? at : located_on_plane_hidden_below(object.box, y, agent, bbox);
  }
  return located_by_projection(object.box, agent, bbox);
}

// That place in the receptacle's frame, as the bottom centre of the object; nullopt where
// it is not known or lies outside the receptacle.
std::optional<Vec3> drop_sample(const SimObject& object, const SimObject& receptacle,
                                const AgentState& agent, const AlfredBbox& bbox) {
  const std::optional<Vec3> at = locate_put_object(object, receptacle, agent, bbox);
  if (!at) {
    return std::nullopt;
  }
  // A location outside the receptacle is a bbox that misled (partly hidden by a shelf or
  // the door's edge, it puts the object far to the receptacle's side).
  const Vec3 local =
      receptacle.box.to_local(*at - Vec3(0.0, object.box.center.y() - object.box.min_y(), 0.0));
  if (((local.cwiseAbs() - receptacle.box.half_extents).array() > kDropSampleSlack).any()) {
    return std::nullopt;
  }
  return local;
}

struct UntouchedSample {
  OrientedBox box;
  Vec3 pivot = Vec3::Zero();  // the pose's position, as the object's id gives it
  AgentState agent;
  AlfredBbox bbox{};
  std::string floor_plan;
  // The reference the box was made from (nullptr: none of the type), and the pose's
  // rotation, which takes the reference's frame to the world's.
  const MovableReference* reference = nullptr;
  Mat3 pose = Mat3::Identity();
};

struct BboxSamples {
  std::map<std::string, std::vector<double>> untouched;  // by object type
  std::map<std::string, std::vector<double>> placed;     // by receptacle type
  std::map<std::string, std::vector<UntouchedSample>> untouched_samples;
  // Where what the expert put in a static container or basin (drawers aside, they move)
  // lies, by floor plan, receptacle id and object type (drop_sample).
  std::map<std::string, std::map<std::string, std::map<std::string, std::vector<Vec3>>>> drops;
  // Where what the expert put on a static surface lies (the centre, in the surface's frame),
  // by floor plan, surface id, and the pose it was put from and its type.
  using PoseKey = std::tuple<long long, long long, int, int, std::string>;  // cm, cm, deg, deg
  std::map<std::string, std::map<std::string, std::map<PoseKey, std::vector<Vec3>>>> on_surface;
};

BboxSamples::PoseKey pose_key(const AgentState& a, const std::string& type) {
  return {std::llround(a.x * 100.0), std::llround(a.z * 100.0), a.rotation, a.horizon, type};
}

// The bbox IoU of every interaction with a movable object nobody touched before, and with
// an object the expert put somewhere, the first time it comes back to it; and the drop
// samples of what was put in containers and basins.
BboxSamples bbox_samples(const std::map<std::string, const SceneAsset*>& assets,
                         const std::vector<const Trajectory*>& trajectories) {
  BboxSamples out;
  for (const Trajectory* t : trajectories) {
    const auto it = assets.find(t->scene.floor_plan);
    if (it == assets.end() || !t->has_plan()) {
      continue;
    }
    World world = make_episode_world(*it->second, *t);
    // Where each object was when it was last known to match ALFRED's: at the reset, or
    // just after the expert put it (with the receptacle's type).
    std::vector<Vec3> start;
    for (const SimObject& o : world.objects()) {
      start.push_back(o.box.center);
    }
    std::set<std::string> touched;
    std::map<int, std::pair<Vec3, int>> put;  // object -> {where it was put, receptacle}
    std::map<int, AgentState> put_from;       // object -> the agent when it was put
    for (const LowAction& low : t->low_actions) {
      const Action action = expert_action(low);
      const int index = world.resolve(action.object_id);
      if (low.interaction && index >= 0) {
        const SimObject& o = world.objects()[index];
        const double iou = projected_bbox_iou(o.box, world.agent(), low.interaction->bbox);
        if (iou >= 0.0 && touched.count(action.object_id) == 0 && !o.is_static &&
            (o.box.center - start[index]).norm() < 1e-9) {
          out.untouched[o.type].push_back(iou);
          if (const auto id = try_parse_object_id(o.id); id && o.type == id->object_type()) {
            const Vec3 pivot(id->x, id->y, id->z);
            const MovableReference* ref = nearest_movable(*it->second, o.type, pivot);
            out.untouched_samples[o.type].push_back(
                {o.box, pivot, world.agent(), low.interaction->bbox, t->scene.floor_plan, ref,
                 ref != nullptr ? Mat3(o.box.axes * ref->local_axes.transpose())
                                : Mat3::Identity()});
          }
        }
        if (const auto p = put.find(index); p != put.end()) {
          const SimObject& r = world.objects()[p->second.second];
          const bool unmoved = (o.box.center - p->second.first).norm() < 1e-9;
          if (iou >= 0.0 && unmoved) {
            out.placed[r.type].push_back(iou);
          }
          if (unmoved && r.is_static && !places_inside(r.type) && !is_specific_receptacle(r.type)) {
            if (const auto at =
                    on_plane_from_bbox(o.box.center.y(), world.agent(), low.interaction->bbox)) {
              auto& by_pose = out.on_surface[t->scene.floor_plan][r.id];
              // The middle of its edge nearest the agent (SurfaceDrop).
              const Vec3 facing = put_from[index].forward();
              const Vec3 local = r.box.to_local(*at - facing * o.box.half_extent_along(facing));
              by_pose[pose_key(put_from[index], o.type)].push_back(local);
              by_pose[pose_key(put_from[index], "")].push_back(local);
            }
          }
          if (unmoved && r.is_static && r.type != "Drawer" && places_inside(r.type)) {
            if (const auto d = drop_sample(o, r, world.agent(), low.interaction->bbox)) {
              out.drops[t->scene.floor_plan][r.id][o.type].push_back(*d);
            }
          }
          put.erase(p);
        }
      }
      touched.insert(action.object_id);
      touched.insert(low.api_action.object_id);
      const int held = world.held();
      const StepResult r = world.step(action);
      // Slices start where the cut leaves them.
      for (std::size_t k = start.size(); k < world.objects().size(); ++k) {
        start.push_back(world.objects()[k].box.center);
      }
      if (action.type == ActionType::kPutObject && r.success && held >= 0 && index >= 0) {
        put[held] = {world.objects()[held].box.center, index};
        put_from[held] = world.agent();
      }
    }
  }
  return out;
}

BboxFit mean_of(const std::vector<double>& values) {
  BboxFit fit;
  fit.samples = static_cast<int>(values.size());
  for (double v : values) {
    fit.mean_iou += v;
  }
  fit.mean_iou = values.empty() ? 0.0 : fit.mean_iou / static_cast<double>(values.size());
  return fit;
}

}  // namespace

std::map<std::string, std::map<std::string, DropPoints>> calibrate_drop_points(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories) {
  const BboxSamples all_samples = bbox_samples(assets, trajectories);
  const auto& samples = all_samples.drops;
  std::map<std::string, std::map<std::string, DropPoints>> out;
  for (const auto& [plan, surfaces] : all_samples.on_surface) {
    for (const auto& [id, by_pose] : surfaces) {
      for (const auto& [key, points] : by_pose) {
        if (static_cast<int>(points.size()) < kMinTypeDropSamples) {
          continue;
        }
        SurfaceDrop d;
        d.x = static_cast<double>(std::get<0>(key)) / 100.0;
        d.z = static_cast<double>(std::get<1>(key)) / 100.0;
        d.rotation = std::get<2>(key);
        d.horizon = std::get<3>(key);
        d.object_type = std::get<4>(key);
        d.point = median_point(points);
        out[plan][id].on_surface.push_back(std::move(d));
      }
    }
  }
  for (const auto& [plan, receptacles] : samples) {
    for (const auto& [id, by_type] : receptacles) {
      const auto parsed = try_parse_object_id(id);
      const bool fridge = parsed && parsed->object_type() == "Fridge";
      std::vector<Vec3> all;
      DropPoints drops;
      for (const auto& [type, points] : by_type) {
        // Slices in a fridge count for their own type's point, not the fridge's: a slice
        // lands where a whole would not.
        if (!fridge || unsliced_type(type) == type) {
          all.insert(all.end(), points.begin(), points.end());
        }
        if (static_cast<int>(points.size()) >= kMinTypeDropSamples) {
          drops.by_type[type] = median_point(points);
        }
      }
      if (static_cast<int>(all.size()) >= kMinDropSamples) {
        drops.any = median_point(all);
      }
      if (drops.any || !drops.by_type.empty()) {
        out[plan][id].any = drops.any;
        out[plan][id].by_type = drops.by_type;
      }
    }
  }
  return out;
}

void measure_bbox_fidelity(const std::map<std::string, const SceneAsset*>& assets,
                           const std::vector<const Trajectory*>& trajectories,
                           ShapeCalibration* calibration) {
  const BboxSamples samples = bbox_samples(assets, trajectories);
  for (const auto& [type, ious] : samples.untouched) {
    calibration->untouched[type] = mean_of(ious);
  }
  for (const auto& [type, ious] : samples.placed) {
    calibration->placed[type] = mean_of(ious);
  }
}

namespace {

// Per type, the mean bbox IoU of the scenes' movables turned by 0 to 3 quarter turns about
// their up axis, into `calibration`'s fits (their samples and mean_iou).
void measure_quarter_turns(const std::map<std::string, const SceneAsset*>& assets,
                           const std::vector<const Trajectory*>& trajectories,
                           ShapeCalibration* calibration) {
  for (int k = 0; k < 4; ++k) {
    const SceneCopies turned = changed_copies(assets, [&](SceneAsset* a) {
      std::map<std::string, int> all;
      for (const MovableReference& m : a->movables) {
        all[m.object_type] = k;
      }
      turn_movables(a, all);
    });
    for (const auto& [type, ious] : bbox_samples(turned.view, trajectories).untouched) {
      const BboxFit m = mean_of(ious);
      ShapeFit& fit = calibration->by_type[type];
      fit.samples = m.samples;
      fit.mean_iou[k] = m.mean_iou;
    }
  }
}

// The object types of the scenes' movables.
std::set<std::string> movable_types_of(const std::map<std::string, const SceneAsset*>& assets) {
  std::set<std::string> movable_types;
  for (const auto& [plan, asset] : assets) {
    for (const MovableReference& m : asset->movables) {
      movable_types.insert(m.object_type);
    }
  }
  return movable_types;
}

// Keeps the fits of movable types only and turns each type by its best quarter turn, where
// enough samples show it gains kMinIouGain over none.
void choose_quarter_turns(const std::set<std::string>& movable_types,
                          ShapeCalibration* calibration) {
  for (auto it = calibration->by_type.begin(); it != calibration->by_type.end();) {
    it = movable_types.count(it->first) > 0 ? std::next(it) : calibration->by_type.erase(it);
  }
  for (auto& [type, fit] : calibration->by_type) {
    const int best = static_cast<int>(std::max_element(fit.mean_iou.begin(), fit.mean_iou.end()) -
                                      fit.mean_iou.begin());
    if (fit.samples >= kMinCalibrationSamples &&
        fit.mean_iou[best] >= fit.mean_iou[0] + kMinIouGain) {
      fit.quarter_turns = best;
    }
  }
}

// The mean bbox IoU over `samples` of the shape `drawn` in each sample's box moved by
// `reach` and `lift`, slimmed by `girth` and made lower by `stature` (see fit_box_move).
double moved_mean_iou(const std::vector<UntouchedSample>& samples, Shape drawn, double reach,
                      double lift, double girth, double stature) {
  double sum = 0.0;
  for (const UntouchedSample& x : samples) {
    OrientedBox box = x.box;
    for (int k : {0, 2}) {
      box.center[k] = x.pivot[k] + reach * (x.box.center[k] - x.pivot[k]);
    }
    box.center.y() += lift;
    box.half_extents = slimmed(box.half_extents, girth);
    box = statured(box, stature);
    sum += std::max(0.0, projected_points_iou(outline_points(box, drawn), x.agent, x.bbox));
  }
  return sum / static_cast<double>(samples.size());
}

// Fits one type's box to its untouched samples' bboxes: the reach and lift first (jointly),
// then the girth, then the stature, each kept where it gains; none kept unless enough
// samples show they gain kMinLiftGain together.
void fit_box_move(const std::string& type, const std::vector<UntouchedSample>& samples,
                  ShapeFit* fit) {
  // The box moved (its centre's horizontal offset from the pivot scaled by `reach`, and
  // lifted), slimmed (its two smaller half extents scaled by `girth`: a knife's box is
  // thicker than its blade, a salt shaker's wider than the cylinder the bboxes show) and
  // made lower (`stature`: a remote's box is taller than what the bboxes show), each
  // judged by the bbox of the shape the renderer draws in the box: an ellipsoid's or a
  // cylinder's is narrower than its box's, which the fit must not make up for.
  const Shape drawn = shape_of(type);
  const auto mean_iou = [&](double reach, double lift, double girth, double stature) {
    return moved_mean_iou(samples, drawn, reach, lift, girth, stature);
  };
  const double unmoved = mean_iou(1.0, 0.0, 1.0, 1.0);
  double best_iou = unmoved;
  for (double reach : kReaches) {
    for (int step = -kMaxLiftSteps; step <= kMaxLiftSteps; ++step) {
      const double iou = mean_iou(reach, step * kLiftStep, 1.0, 1.0);
      if (iou > best_iou) {
        best_iou = iou;
        fit->reach = reach;
        fit->lift = step * kLiftStep;
      }
    }
  }
  for (double girth : kGirths) {
    const double iou = mean_iou(fit->reach, fit->lift, girth, 1.0);
    if (iou > best_iou) {
      best_iou = iou;
      fit->girth = girth;
    }
  }
  for (double stature : kStatures) {
    const double iou = mean_iou(fit->reach, fit->lift, fit->girth, stature);
    if (iou > best_iou) {
      best_iou = iou;
      fit->stature = stature;
    }
  }
  if (static_cast<int>(samples.size()) < kMinCalibrationSamples ||
      best_iou < unmoved + kMinLiftGain) {
    fit->reach = 1.0;
    fit->lift = 0.0;
    fit->girth = 1.0;
    fit->stature = 1.0;
  }
  fit->mean_iou_moved = fit->moved() ? best_iou : unmoved;
}

}  // namespace

ShapeCalibration calibrate_movable_shapes(const std::map<std::string, const SceneAsset*>& assets,
                                          const std::vector<const Trajectory*>& trajectories) {
  ShapeCalibration calibration;
  // First the turn of each type's shape: the quarter turn that best matches the bboxes.
  measure_quarter_turns(assets, trajectories, &calibration);
  const std::set<std::string> movable_types = movable_types_of(assets);
  choose_quarter_turns(movable_types, &calibration);
  // Then the height of each turned shape: the lift that best matches the bboxes.
  const SceneCopies turned =
      changed_copies(assets, [&](SceneAsset* a) { turn_movables(a, calibration.turns()); });
  for (const auto& entry : bbox_samples(turned.view, trajectories).untouched_samples) {
    const std::string& type = entry.first;
    if (movable_types.count(type) == 0) {
      continue;
    }
    fit_box_move(type, entry.second, &calibration.by_type[type]);
  }
  return calibration;
}

std::map<std::string, BasinRim> calibrate_basin_rims(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories) {
  // Every interaction with a basin: the basin's box, the agent and the recorded bbox.
  struct Sample {
    OrientedBox box;
    AgentState agent;
    AlfredBbox bbox;
  };
  std::map<std::string, std::vector<Sample>> samples;
  for (const Trajectory* t : trajectories) {
    const auto it = assets.find(t->scene.floor_plan);
    if (it == assets.end() || !t->has_plan()) {
      continue;
    }
    World world = make_episode_world(*it->second, *t);
    for (const LowAction& low : t->low_actions) {
      const Action action = expert_action(low);
      const int target = world.find(low.interaction ? action.object_id : std::string());
      if (target >= 0 && is_basin_type(world.objects()[target].type) &&
          world.objects()[target].box.upright()) {
        samples[world.objects()[target].type].push_back(
            {world.objects()[target].box, world.agent(), low.interaction->bbox});
      }
      world.step(action);
    }
  }
  std::map<std::string, BasinRim> out;
  for (const auto& entry : samples) {
    const std::vector<Sample>& of_type = entry.second;
    const auto mean_iou = [&](double lowered) {
      double sum = 0.0;
      for (const Sample& x : of_type) {
        sum += std::max(0.0, projected_bbox_iou(lowered_top(x.box, lowered), x.agent, x.bbox));
      }
      return sum / static_cast<double>(of_type.size());
    };
    BasinRim rim;
    rim.samples = static_cast<int>(of_type.size());
    rim.mean_iou_before = rim.mean_iou = mean_iou(0.0);
    for (int k = 1; k <= kMaxRimSteps; ++k) {
      if (const double iou = mean_iou(k * kRimStep); iou > rim.mean_iou) {
        rim.mean_iou = iou;
        rim.lowered = k * kRimStep;
      }
    }
    if (rim.samples < kMinCalibrationSamples || rim.mean_iou < rim.mean_iou_before + kMinLiftGain) {
      rim.lowered = 0.0;
    }
    out[entry.first] = rim;
  }
  return out;
}

OrientedBox lowered_top(const OrientedBox& box, double share) {
  OrientedBox b = box;
  const double cut = share * box.half_extents.y();
  b.half_extents.y() -= cut;
  b.center -= box.axes.col(1) * cut;
  return b;
}

std::map<std::string, std::map<std::string, int>> calibrate_scene_turns(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories, std::string* report) {
  // The untouched samples of each floor plan and type that come from a reference.
  std::map<std::string, std::map<std::string, std::vector<UntouchedSample>>> grouped;
  for (auto& [type, samples] : bbox_samples(assets, trajectories).untouched_samples) {
    for (UntouchedSample& x : samples) {
      if (x.reference != nullptr) {
        grouped[x.floor_plan][type].push_back(std::move(x));
      }
    }
  }
  std::map<std::string, std::map<std::string, int>> out;
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [plan, by_type] : grouped) {
    for (const auto& entry : by_type) {
      const std::string& type = entry.first;
      const std::vector<UntouchedSample>& samples = entry.second;
      if (static_cast<int>(samples.size()) < kMinCalibrationSamples) {
        continue;
      }
      // Mean bbox IoU with the reference turned `q` quarters about its pivot.
      const auto mean_iou = [&](int q) {
        const Mat3 turn = yaw_rotation(90.0 * q);
        double sum = 0.0;
        for (const UntouchedSample& x : samples) {
          const MovableReference& ref = *x.reference;
          OrientedBox box = x.box;
          const Vec3 pivot = x.box.center - x.pose * ref.pivot_to_center;
          box.center = pivot + x.pose * turn * ref.pivot_to_center;
          box.axes = x.pose * turn * ref.local_axes;
          sum += std::max(0.0, projected_bbox_iou(box, x.agent, x.bbox));
        }
        return sum / static_cast<double>(samples.size());
      };
      const double before = mean_iou(0);
      const auto [best_turn, best] = best_quarter_turn(mean_iou);
      if (best_turn != 0 && best >= before + kMinIouGain) {
        out[plan][type] = best_turn;
        j[plan][type] = {{"samples", samples.size()},
                         {"quarter_turns", best_turn},
                         {"mean_bbox_iou_before", before},
                         {"mean_bbox_iou", best}};
      }
    }
  }
  *report = j.dump();
  return out;
}

std::set<std::string> calibrate_floating_types(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories, std::string* report) {
  std::map<std::string, std::vector<double>> floats;  // by type
  for (const Trajectory* t : trajectories) {
    const auto it = assets.find(t->scene.floor_plan);
    if (it == assets.end()) {
      continue;
    }
    const World world = make_episode_world(*it->second, *t);
    for (const SimObject& o : world.objects()) {
      if (o.is_static || o.parent < 0) {
        continue;
      }
      const SimObject& support = world.objects()[o.parent];
      if (support.is_static && !places_inside(support.type)) {
        floats[o.type].push_back(o.box.min_y() - support.box.max_y());
      }
    }
  }
  std::set<std::string> out;
  nlohmann::json j = nlohmann::json::object();
  for (auto& [type, values] : floats) {
    if (static_cast<int>(values.size()) < kMinCalibrationSamples) {
      continue;
    }
    std::sort(values.begin(), values.end());
    const double lower_quartile = values[values.size() / 4];
    if (lower_quartile > kFloatingQuartile) {
      out.insert(type);
      j[type] = {{"samples", values.size()},
                 {"lower_quartile", lower_quartile},
                 {"median", values[values.size() / 2]}};
    }
  }
  *report = j.dump();
  return out;
}

void settle_movables(SceneAsset* asset, const std::set<std::string>& types) {
  for (MovableReference& m : asset->movables) {
    m.settles = m.settles || types.count(m.object_type) > 0;
  }
}

}  // namespace hlsm
