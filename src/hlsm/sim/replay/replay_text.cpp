#include "hlsm/sim/replay/replay_text.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace hlsm {

namespace {

// printf into a string of whatever length it takes (failure messages run long).
template <typename... Values>
std::string formatted(const char* format, Values... values) {
  std::string line(static_cast<std::size_t>(std::snprintf(nullptr, 0, format, values...)), '\0');
  std::snprintf(line.data(), line.size() + 1, format, values...);
  return line;
}

std::string failed_action(const ReplayFailure& f) {
  return formatted("step %d %s %s failed: %s", f.step, f.action.c_str(), f.object_id.c_str(),
                   f.message.c_str());
}

// What first went wrong in a failed episode, in one line. By mask, a disagreement need not
// fail the episode where it happens (a slice picked beside the recorded one still goes on),
// so the first failed action is named too when it comes later.
std::string first_trouble(InteractMode mode, const ReplayEpisode& e) {
  if (mode == InteractMode::kMask) {
    if (const ReplayEpisode::MaskRecord* m = first_disagreement(e)) {
      const std::string chosen = m->chosen_id.empty() ? "nothing" : m->chosen_id;
      std::string line =
          formatted("step %d %s %s: the mask selects %s (the recorded object's mask IoU %.2f)",
                    m->step, m->action.c_str(), m->target_id.c_str(), chosen.c_str(), m->iou);
      if (!e.failures.empty() && e.failures.front().step > m->step) {
        line += "; then " + failed_action(e.failures.front());
      }
      return line;
    }
  }
  if (!e.failures.empty()) {
    return failed_action(e.failures.front());
  }
  return formatted("goal conditions %d of %d, no action failed", e.goal.met, e.goal.total);
}

}  // namespace

std::string replay_report_text(InteractMode mode, const std::vector<ReplayEpisode>& episodes,
                               int max_listed) {
  std::map<std::string, ReplaySummary> by_room;
  for (const ReplayEpisode& e : episodes) {
    by_room[std::string(room_type_name(e.room_type))].add(e);
  }
  const bool mask = mode == InteractMode::kMask;
  std::string out = mask ? "by room type: episodes, goal success, mask agreement, mask IoU\n"
                         : "by room type: episodes, goal success\n";
  for (const auto& [room, s] : by_room) {
    out += formatted("  %-12s %5d  %.4f", room.c_str(), s.episodes, s.goal_success_rate());
    out += mask ? formatted("  %.4f  %.4f\n", s.mask_agreement(), s.mask_iou()) : "\n";
  }
  std::vector<const ReplayEpisode*> failed;
  for (const ReplayEpisode& e : episodes) {
    if (!e.goal_success()) {
      failed.push_back(&e);
    }
  }
  if (failed.empty()) {
    return out + "no episode failed\n";
  }
  out += formatted("%zu failed episode%s, by what first went wrong:\n", failed.size(),
                   failed.size() == 1 ? "" : "s");
  const std::size_t listed = std::min(failed.size(), static_cast<std::size_t>(max_listed));
  for (std::size_t i = 0; i < listed; ++i) {
    out += "  " + failed[i]->trajectory + ": " + first_trouble(mode, *failed[i]) + "\n";
  }
  if (listed < failed.size()) {
    out += formatted("  and %zu more (--json FILE lists them all)\n", failed.size() - listed);
  }
  return out;
}

}  // namespace hlsm
