#include "hlsm/sim/assets/slice_calibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <set>

#include <nlohmann/json.hpp>

#include "hlsm/core/object_id.h"
#include "hlsm/sim/assets/bbox_geometry.h"
#include "hlsm/sim/assets/calibration_support.h"
#include "hlsm/sim/replay/expert_replay.h"
#include "hlsm/sim/world/episode_setup.h"
#include "hlsm/sim/world/world.h"

namespace hlsm {

namespace {

// Calls `visit` for every pickup of a slice nobody touched since the cut, with the world
// just before it and the ids the expert has touched so far.
void for_each_fresh_slice_pickup(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories,
    const std::function<void(const std::string&, const World&, const LowAction&, const ObjectId&,
                             const std::set<std::string>&)>& visit) {
  for (const Trajectory* t : trajectories) {
    const auto it = assets.find(t->scene.floor_plan);
    if (it == assets.end() || !t->has_plan()) {
      continue;
    }
    World world = make_episode_world(*it->second, *t);
    std::set<std::string> touched;
    std::map<std::string, Vec3> cut_at;  // slice id -> centre when cut
    for (const LowAction& low : t->low_actions) {
      const Action action = expert_action(low);
      const int index = world.resolve(action.object_id);
      const auto id = try_parse_object_id(action.object_id);
      if (low.interaction && action.type == ActionType::kPickupObject && index >= 0 && id &&
          id->is_slice() && touched.count(action.object_id) == 0 &&
          (world.objects()[index].box.center - cut_at[action.object_id]).norm() < 1e-9) {
        visit(t->scene.floor_plan, world, low, *id, touched);
      }
      touched.insert(action.object_id);
      const std::size_t before = world.objects().size();
      world.step(action);
      for (std::size_t k = before; k < world.objects().size(); ++k) {
        cut_at[world.objects()[k].id] = world.objects()[k].box.center;
      }
    }
  }
}

// For every fresh slice pickup: whether the slice whose centre projects nearest the
// recorded bbox's centre is the recorded one. By whole type, then floor plan.
using SliceHits = std::map<std::string, std::map<std::string, std::vector<int>>>;
SliceHits slice_hits(const std::map<std::string, const SceneAsset*>& assets,
                     const std::vector<const Trajectory*>& trajectories) {
  SliceHits out;
  for_each_fresh_slice_pickup(
      assets, trajectories,
      [&](const std::string& floor_plan, const World& world, const LowAction& low,
          const ObjectId& id, const std::set<std::string>& touched) {
        const auto [u, v] = bbox_centre(low.interaction->bbox);
        const Mat3 axes = world.agent().camera_axes();
        const Vec3 eye = world.agent().camera_position();
        const std::string& picked = low.api_action.object_id;
        const std::string whole = picked.substr(0, picked.rfind('|'));
        double best = 1e30;
        std::string nearest;
        for (const SimObject& o : world.objects()) {
          if (o.id.rfind(whole + "|", 0) != 0 || touched.count(o.id) > 0) {
            continue;
          }
          if (const auto c = pixel_of(axes.transpose() * (o.box.center - eye))) {
            const double d = std::hypot((*c)[0] - u, (*c)[1] - v);
            if (d < best) {
              best = d;
              nearest = o.id;
            }
          }
        }
        out[id.type][floor_plan].push_back(nearest == picked ? 1 : 0);
      });
  return out;
}

// Where the slices the expert picks fresh lie in their whole's box: the ray through the
// recorded bbox's centre meets the whole's centre height there. By whole type and slice
// number, in the box's frame as fractions of its half extents.
std::map<std::string, std::map<int, std::vector<Vec3>>> slice_offset_samples(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories) {
  std::map<std::string, std::map<int, std::vector<Vec3>>> samples;
  for_each_fresh_slice_pickup(
      assets, trajectories,
      [&](const std::string& /*floor_plan*/, const World& world, const LowAction& low,
          const ObjectId& id, const std::set<std::string>& /*touched*/) {
        const std::string& picked = low.api_action.object_id;
        const int whole_index = world.resolve(picked.substr(0, picked.rfind('|')));
        if (whole_index < 0) {
          return;
        }
        const OrientedBox& whole = world.objects()[whole_index].box;
        const auto at = on_plane_from_bbox(whole.center.y(), world.agent(), low.interaction->bbox);
        if (at) {
          samples[id.type][id.slice_index()].push_back(
              whole.to_local(*at).cwiseQuotient(whole.half_extents));
        }
      });
  return samples;
}

// The hits of every floor plan together.
std::vector<int> all_plans(const std::map<std::string, std::vector<int>>& by_plan) {
  std::vector<int> all;
  for (const auto& entry : by_plan) {
    all.insert(all.end(), entry.second.begin(), entry.second.end());
  }
  return all;
}

double share_of_hits(const std::vector<int>& hits) {
  return hits.empty() ? 0.0
                      : static_cast<double>(std::count(hits.begin(), hits.end(), 1)) /
                            static_cast<double>(hits.size());
}

// The row through the per-slice medians, least squares weighted by their samples; nullopt
// with fewer than two slice numbers of kMinSliceSamples each.
std::optional<SliceRow> fit_slice_row(const std::map<int, SliceOffset>& offsets) {
  double w = 0.0;
  double wk = 0.0;
  double wkk = 0.0;
  Vec3 wy = Vec3::Zero();
  Vec3 wky = Vec3::Zero();
  int used = 0;
  for (const auto& [k, o] : offsets) {
    if (o.samples < kMinSliceSamples) {
      continue;
    }
    const double n = o.samples;
    const double x = k - 1;
    w += n;
    wk += n * x;
    wkk += n * x * x;
    wy += n * o.offset;
    wky += n * x * o.offset;
    ++used;
  }
  const double det = w * wkk - wk * wk;
  if (used < 2 || det <= 0.0) {
    return std::nullopt;
  }
  SliceRow row;
  row.step = (w * wky - wk * wy) / det;
  row.first = (wy - wk * row.step) / w;
  return row;
}

}  // namespace

void lay_slice_rows(SceneAsset* asset, const std::map<std::string, SliceFit>& fits) {
  for (MovableReference& m : asset->movables) {
    if (const auto f = fits.find(m.object_type); f != fits.end()) {
      m.slice_row = f->second.row;
    }
  }
}

std::map<std::string, SliceFit> calibrate_slice_rows(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories) {
  std::map<std::string, SliceFit> fits;
  for (const auto& [type, by_number] : slice_offset_samples(assets, trajectories)) {
    SliceFit& fit = fits[type];
    for (const auto& [k, points] : by_number) {
      SliceOffset& o = fit.offsets[k];
      o.samples = static_cast<int>(points.size());
      o.offset = median_point(points);
      std::vector<Vec3> deviations;
      deviations.reserve(points.size());
      for (const Vec3& p : points) {
        deviations.emplace_back((p - o.offset).cwiseAbs());
      }
      o.spread = median_point(deviations);
    }
    fit.row = fit_slice_row(fit.offsets);
  }
  for (const auto& [type, by_plan] : slice_hits(assets, trajectories)) {
    const std::vector<int> hits = all_plans(by_plan);
    fits[type].samples = static_cast<int>(hits.size());
    fits[type].agreement_before = share_of_hits(hits);
  }
  const SceneCopies rowed = changed_copies(assets, [&](SceneAsset* a) { lay_slice_rows(a, fits); });
  for (const auto& [type, by_plan] : slice_hits(rowed.view, trajectories)) {
    SliceFit& fit = fits[type];
    fit.agreement = share_of_hits(all_plans(by_plan));
    fit.hits_by_plan = by_plan;
    if (fit.samples < kMinCalibrationSamples ||
        fit.agreement < fit.agreement_before + kMinIouGain) {
      fit.row.reset();
    }
  }
  return fits;
}

SliceRow turned_row(const SliceRow& row, const Vec3& half_extents, int quarter_turns) {
  // The row is in fractions of the half extents: turn it in metres.
  const Mat3 turn = yaw_rotation(90.0 * quarter_turns);
  SliceRow out;
  out.first = (turn * row.first.cwiseProduct(half_extents)).cwiseQuotient(half_extents);
  out.step = (turn * row.step.cwiseProduct(half_extents)).cwiseQuotient(half_extents);
  return out;
}

void turn_slice_rows(SceneAsset* asset, const std::map<std::string, int>& quarter_turns) {
  for (MovableReference& m : asset->movables) {
    const auto it = quarter_turns.find(m.object_type);
    if (m.slice_row && it != quarter_turns.end() && it->second % 4 != 0) {
      m.slice_row = turned_row(*m.slice_row, m.half_extents, it->second);
    }
  }
}

std::map<std::string, std::map<std::string, int>> calibrate_scene_slice_turns(
    const std::map<std::string, const SceneAsset*>& assets,
    const std::vector<const Trajectory*>& trajectories, const std::map<std::string, SliceFit>& fits,
    std::string* report) {
  // The hits with every row turned 0 (the fit's own), 1, 2 and 3 quarters.
  std::set<std::string> rowed;
  std::array<SliceHits, 4> hits;
  for (const auto& [type, fit] : fits) {
    if (fit.row) {
      rowed.insert(type);
      hits[0][type] = fit.hits_by_plan;
    }
  }
  for (int q = 1; q < 4; ++q) {
    std::map<std::string, int> all;
    for (const std::string& type : rowed) {
      all[type] = q;
    }
    const SceneCopies turned =
        changed_copies(assets, [&](SceneAsset* a) { turn_slice_rows(a, all); });
    hits[q] = slice_hits(turned.view, trajectories);
  }
  std::map<std::string, std::map<std::string, int>> out;
  nlohmann::json j = nlohmann::json::object();
  // Named loop variables, not structured bindings: the lambda below captures them.
  for (const auto& type_entry : hits[0]) {
    const std::string& type = type_entry.first;
    for (const auto& plan_entry : type_entry.second) {
      const std::string& plan = plan_entry.first;
      const std::vector<int>& before_hits = plan_entry.second;
      if (static_cast<int>(before_hits.size()) < kMinCalibrationSamples) {
        continue;
      }
      const double before = share_of_hits(before_hits);
      const auto [best_turn, best] =
          best_quarter_turn([&](int q) { return share_of_hits(hits[q][type][plan]); });
      // One more pickup is noise with a dozen samples.
      const double gained = (best - before) * static_cast<double>(before_hits.size());
      if (best_turn != 0 && best >= before + kMinIouGain && gained >= kMinSliceTurnGain - 1e-9) {
        out[plan][type] = best_turn;
        j[plan][type] = {{"samples", before_hits.size()},
                         {"quarter_turns", best_turn},
                         {"nearest_slice_agreement_before", before},
                         {"nearest_slice_agreement", best}};
      }
    }
  }
  *report = j.dump();
  return out;
}

std::string slice_fits_json(const std::map<std::string, SliceFit>& fits) {
  nlohmann::json j = nlohmann::json::object();
  const auto vec = [](const Vec3& v) { return nlohmann::json{v.x(), v.y(), v.z()}; };
  for (const auto& [type, fit] : fits) {
    nlohmann::json offsets = nlohmann::json::object();
    for (const auto& [k, o] : fit.offsets) {
      offsets[std::to_string(k)] = {
          {"samples", o.samples}, {"median", vec(o.offset)}, {"median_deviation", vec(o.spread)}};
    }
    j[type] = {{"samples", fit.samples},
               {"nearest_slice_agreement_before", fit.agreement_before},
               {"nearest_slice_agreement", fit.agreement},
               {"offsets", offsets},
               {"row", fit.row ? nlohmann::json{{"first", vec(fit.row->first)},
                                                {"step", vec(fit.row->step)}}
                               : nlohmann::json(nullptr)}};
  }
  return j.dump();
}

}  // namespace hlsm
