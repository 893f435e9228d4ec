#include "hlsm/sim/replay/expert_replay.h"

#include <array>

#include <nlohmann/json.hpp>

#include "hlsm/core/error.h"
#include "hlsm/sim/render/renderer.h"
#include "hlsm/sim/world/episode_setup.h"

namespace hlsm {

using nlohmann::json;

Action expert_action(const LowAction& low) {
  const auto type = parse_action_type(low.api_action.action);
  if (!type) {
    throw Error("unknown expert action '" + low.api_action.action + "'");
  }
  if (is_navigation(*type)) {
    return Action::navigation(*type);
  }
  // PutObject names the held object and the receptacle; the receptacle is the target.
  const std::string& target = *type == ActionType::kPutObject ? low.api_action.receptacle_object_id
                                                              : low.api_action.object_id;
  return Action::with_object(*type, target);
}

const ReplayEpisode::MaskRecord* first_disagreement(const ReplayEpisode& episode) {
  for (const auto& m : episode.mask_records) {
    if (m.chosen_id != m.target_id) {
      return &m;
    }
  }
  return nullptr;
}

namespace {

double ratio(long long a, long long b) {
  return b > 0 ? static_cast<double>(a) / b : 0.0;
}

double mask_iou(const BinaryMask& a, const BinaryMask& b) {
  long long both = 0;
  long long either = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    both += (a.pixels[i] & b.pixels[i]) != 0 ? 1 : 0;
    either += (a.pixels[i] | b.pixels[i]) != 0 ? 1 : 0;
  }
  return either > 0 ? static_cast<double>(both) / either : 0.0;
}

// [x0, y0, x1, y1] of the mask's pixels, inclusive; {0, 0, -1, -1} when empty.
std::array<int, 4> pixel_box(const BinaryMask& m) {
  // ALFRED's bbox has its rows one down, and {0, 0, 0, 0} (a row 0 it cannot hold) when
  // empty.
  const AlfredBbox b = alfred_bbox(m);
  return b[1] == 0 ? std::array<int, 4>{0, 0, -1, -1}
                   : std::array<int, 4>{b[0], b[1] - 1, b[2], b[3] - 1};
}

}  // namespace

ReplayEpisode replay_trajectory(const SceneAsset& asset, const Trajectory& t, Renderer* renderer) {
  if (!t.has_plan()) {
    throw Error(t.path.string() + " has no plan to replay (test split)");
  }
  ReplayEpisode e;
  e.trajectory = t.split_key;
  e.floor_plan = t.scene.floor_plan;
  e.room_type = asset.room_type;
  e.task_type = *t.task_type;
  World world = make_episode_world(asset, t);
  for (std::size_t i = 0; i < t.low_actions.size(); ++i) {
    Action action = expert_action(t.low_actions[i]);
    const auto& interaction = t.low_actions[i].interaction;
    if (renderer != nullptr && is_interaction(action.type)) {
      if (!interaction || !interaction->has_mask) {
        throw Error(t.path.string() + ": low action " + std::to_string(i) +
                    " has no recorded mask (the shared copy keeps masks in valid_seen only)");
      }
      const BinaryMask recorded = decode_rle(interaction->mask);
      const RenderedFrame frame = renderer->render(world);
      const int chosen = select_object_by_mask(world, frame, recorded);
      const int expected = world.resolve(action.object_id);
      ++e.mask_interactions;
      if (chosen >= 0 && chosen == expected) {
        ++e.mask_agreements;
      }
      ReplayEpisode::MaskRecord record;
      record.step = static_cast<int>(i);
      record.action = std::string(action_name(action.type));
      record.target_id = action.object_id;
      record.recorded_box = pixel_box(recorded);
      record.recorded_pixels = recorded.count();
      record.after_failure = !e.failures.empty();
      if (expected >= 0) {
        const BinaryMask rendered = frame.instance_mask(expected + 1);
        record.target_type = world.objects()[expected].type;
        record.iou = mask_iou(rendered, recorded);
        record.rendered_box = pixel_box(rendered);
        record.rendered_pixels = rendered.count();
      }
      if (chosen >= 0) {
        record.chosen_id = world.objects()[chosen].id;
        record.chosen_type = world.objects()[chosen].type;
      }
      e.mask_iou_sum += record.iou;
      e.mask_records.push_back(std::move(record));
      action.object_id = chosen >= 0 ? world.objects()[chosen].id : std::string();
      action.mask = recorded;
      world.set_frame_visibility(visible_in_frame(world, frame));
    }
    const StepResult r = world.step(action);
    world.clear_frame_visibility();
    if (is_navigation(action.type)) {
      ++e.navigation_actions;
      if (action.type == ActionType::kMoveAhead) {
        ++e.move_actions;
        e.navigation_successes += r.success ? 1 : 0;
      }
    } else {
      ++e.interactions;
      e.interaction_successes += r.success ? 1 : 0;
    }
    if (!r.success) {
      e.failures.push_back({static_cast<int>(i), std::string(action_name(action.type)),
                            action.object_id, r.reason, r.message});
    }
  }
  e.goal = goal_conditions_met(e.task_type, GoalTargets::from(*t.pddl_params), world.snapshot());
  return e;
}

void ReplaySummary::add(const ReplayEpisode& e) {
  ++episodes;
  goal_successes += e.goal_success() ? 1 : 0;
  goal_conditions_met += e.goal.met;
  goal_conditions_total += e.goal.total;
  moves += e.move_actions;
  move_successes += e.navigation_successes;
  interactions += e.interactions;
  interaction_successes += e.interaction_successes;
  mask_interactions += e.mask_interactions;
  mask_agreements += e.mask_agreements;
  mask_iou_sum += e.mask_iou_sum;
}

double ReplaySummary::mask_agreement() const {
  return ratio(mask_agreements, mask_interactions);
}
double ReplaySummary::mask_iou() const {
  return mask_interactions > 0 ? mask_iou_sum / static_cast<double>(mask_interactions) : 0.0;
}

namespace {

json summary_json(const ReplaySummary& s) {
  json j = {{"episodes", s.episodes},
            {"goal_success_rate", s.goal_success_rate()},
            {"gc", s.gc()},
            {"nav_success_rate", s.nav_success_rate()},
            {"interaction_success_rate", s.interaction_success_rate()}};
  if (s.mask_interactions > 0) {
    j["mask_agreement"] = s.mask_agreement();
    j["mask_iou"] = s.mask_iou();
    j["mask_interactions"] = s.mask_interactions;
  }
  return j;
}

}  // namespace

double ReplaySummary::goal_success_rate() const {
  return ratio(goal_successes, episodes);
}
double ReplaySummary::gc() const {
  return ratio(goal_conditions_met, goal_conditions_total);
}
double ReplaySummary::nav_success_rate() const {
  return ratio(move_successes, moves);
}
double ReplaySummary::interaction_success_rate() const {
  return ratio(interaction_successes, interactions);
}

namespace {

// A failure's "action:reason", the key failures are counted by.
std::string failure_key(const ReplayFailure& f) {
  return f.action + ":" + std::string(failure_reason_name(f.reason));
}

// A failed episode's entry in "failed_episodes": its goal conditions, its first failure and
// its first mask disagreement, where it has them.
json failed_episode_json(const ReplayEpisode& e) {
  json f = {{"trajectory", e.trajectory},
            {"floor_plan", e.floor_plan},
            {"goal_conditions_met", e.goal.met},
            {"goal_conditions_total", e.goal.total}};
  if (!e.failures.empty()) {
    const ReplayFailure& x = e.failures.front();
    f["first_failure"] = {{"step", x.step},
                          {"action", x.action},
                          {"object_id", x.object_id},
                          {"reason", std::string(failure_reason_name(x.reason))},
                          {"message", x.message}};
  }
  if (const ReplayEpisode::MaskRecord* m = first_disagreement(e)) {
    f["first_disagreement"] = {{"step", m->step},
                               {"action", m->action},
                               {"target", m->target_id},
                               {"chosen", m->chosen_id},
                               {"iou", m->iou}};
  }
  return f;
}

// The episodes' summaries (overall, by room type, by task type) and failure counts.
struct EpisodeTallies {
  ReplaySummary all;
  std::map<std::string, ReplaySummary> by_room;
  std::map<std::string, ReplaySummary> by_task;
  std::map<std::string, int> first_failures;  // failed episodes, by their first failure
  std::map<std::string, int> all_failures;    // failed actions, by failure_key
  json failed = json::array();                // failed_episode_json of each failed episode
};

EpisodeTallies tally_episodes(const std::vector<ReplayEpisode>& episodes) {
  EpisodeTallies t;
  for (const ReplayEpisode& e : episodes) {
    t.all.add(e);
    t.by_room[std::string(room_type_name(e.room_type))].add(e);
    t.by_task[std::string(task_type_name(e.task_type))].add(e);
    for (const ReplayFailure& f : e.failures) {
      ++t.all_failures[failure_key(f)];
    }
    if (!e.goal_success()) {
      ++t.first_failures[e.failures.empty() ? "goal_unmet_without_failure"
                                            : failure_key(e.failures.front())];
      t.failed.push_back(failed_episode_json(e));
    }
  }
  return t;
}

// Summaries by name, as a JSON object of summary_json.
json summaries_json(const std::map<std::string, ReplaySummary>& by_name) {
  json out = json::object();
  for (const auto& [name, s] : by_name) {
    out[name] = summary_json(s);
  }
  return out;
}

// Mask fidelity by the recorded target's type (and, within it, by action), and the
// confusions of one type for another, counted over the mask records.
struct MaskTallies {
  using Fidelity = std::array<double, 3>;  // interactions, agreements, iou sum
  std::map<std::string, Fidelity> by_target;
  std::map<std::string, std::map<std::string, Fidelity>> by_target_action;
  std::map<std::string, int> confusions;  // "target -> chosen" type
};

MaskTallies tally_masks(const std::vector<ReplayEpisode>& episodes) {
  MaskTallies t;
  for (const ReplayEpisode& e : episodes) {
    for (const auto& m : e.mask_records) {
      for (auto* f : {&t.by_target[m.target_type], &t.by_target_action[m.target_type][m.action]}) {
        (*f)[0] += 1;
        (*f)[1] += m.chosen_type == m.target_type ? 1 : 0;
        (*f)[2] += m.iou;
      }
      if (m.chosen_type != m.target_type) {
        ++t.confusions[m.target_type + " -> " +
                       (m.chosen_type.empty() ? "nothing" : m.chosen_type)];
      }
    }
  }
  return t;
}

// "mask_by_target_type": each target type's interactions, agreement and mean mask IoU,
// overall and by action.
json mask_by_target_json(const MaskTallies& t) {
  json targets = json::object();
  for (const auto& [type, f] : t.by_target) {
    json actions = json::object();
    for (const auto& [action, a] : t.by_target_action.at(type)) {
      actions[action] = {{"interactions", static_cast<int>(a[0])},
                         {"agreement", a[1] / a[0]},
                         {"mask_iou", a[2] / a[0]}};
    }
    targets[type] = {{"interactions", static_cast<int>(f[0])},
                     {"agreement", f[1] / f[0]},
                     {"mask_iou", f[2] / f[0]},
                     {"by_action", actions}};
  }
  return targets;
}

// "mask_records": every mask interaction of every episode.
json mask_records_json(const std::vector<ReplayEpisode>& episodes) {
  json records = json::array();
  for (const ReplayEpisode& e : episodes) {
    for (const auto& m : e.mask_records) {
      records.push_back({{"trajectory", e.trajectory},
                         {"step", m.step},
                         {"action", m.action},
                         {"target", m.target_id},
                         {"target_type", m.target_type},
                         {"chosen", m.chosen_id},
                         {"chosen_type", m.chosen_type},
                         {"iou", m.iou},
                         {"recorded_box", m.recorded_box},
                         {"rendered_box", m.rendered_box},
                         {"recorded_pixels", m.recorded_pixels},
                         {"rendered_pixels", m.rendered_pixels},
                         {"after_failure", m.after_failure}});
    }
  }
  return records;
}

// The mask figures over interactions no earlier failure led to: the renderer's own
// fidelity, apart from what a failed interaction does to the rest of its episode.
void add_mask_before_failure(const std::vector<ReplayEpisode>& episodes, json* out) {
  long long clean = 0;
  long long clean_agreements = 0;
  double clean_iou = 0.0;
  for (const ReplayEpisode& e : episodes) {
    for (const auto& m : e.mask_records) {
      if (!m.after_failure) {
        ++clean;
        clean_agreements += !m.chosen_id.empty() && m.chosen_id == m.target_id ? 1 : 0;
        clean_iou += m.iou;
      }
    }
  }
  (*out)["mask_interactions_before_failure"] = clean;
  (*out)["mask_agreement_before_failure"] = ratio(clean_agreements, clean);
  (*out)["mask_iou_before_failure"] = clean > 0 ? clean_iou / static_cast<double>(clean) : 0.0;
}

}  // namespace

std::string replay_report_json(const std::string& split, InteractMode mode,
                               const std::vector<ReplayEpisode>& episodes, double seconds) {
  const EpisodeTallies t = tally_episodes(episodes);
  json out = summary_json(t.all);
  out["split"] = split;
  out["interact"] = mode == InteractMode::kObjectId ? "objectid" : "mask";
  out["goal_successes"] = t.all.goal_successes;
  out["wall_seconds"] = seconds;
  out["by_room_type"] = summaries_json(t.by_room);
  out["by_task_type"] = summaries_json(t.by_task);
  // Mask fidelity by the recorded target's type, and the commonest confusions (only where
  // the episodes recorded mask interactions).
  const MaskTallies masks = tally_masks(episodes);
  if (!masks.by_target.empty()) {
    out["mask_by_target_type"] = mask_by_target_json(masks);
    out["mask_confusions"] = masks.confusions;
    out["mask_records"] = mask_records_json(episodes);
    add_mask_before_failure(episodes, &out);
  }
  out["failed_episodes_by_first_failure"] = t.first_failures;
  out["failed_actions_by_reason"] = t.all_failures;
  out["failed_episodes"] = t.failed;
  return out.dump(2);
}

}  // namespace hlsm
