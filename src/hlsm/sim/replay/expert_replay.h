#pragma once
// Expert replay, the simulator's fidelity measure: each trajectory's low_actions from its
// init_action with every precondition enforced, then ALFRED's goal check.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "hlsm/alfred/goal_conditions.h"
#include "hlsm/alfred/trajectory.h"
#include "hlsm/sim/scene/scene_asset.h"
#include "hlsm/sim/world/world.h"

namespace hlsm {

enum class InteractMode { kObjectId, kMask };

struct ReplayFailure {
  int step = 0;
  std::string action;
  std::string object_id;
  FailureReason reason = FailureReason::kNone;
  std::string message;
};

struct ReplayEpisode {
  std::string trajectory;  // split key
  std::string floor_plan;
  RoomType room_type = RoomType::kKitchen;
  TaskType task_type = TaskType::kPickAndPlaceSimple;
  GoalProgress goal;
  int navigation_actions = 0;
  int navigation_successes = 0;  // MoveAhead only: the others cannot fail by collision
  int move_actions = 0;
  int interactions = 0;
  int interaction_successes = 0;
  std::vector<ReplayFailure> failures;
  // By mask: interactions with a recorded mask, those whose mask selects the recorded
  // object, and the sum of IoUs of the recorded object's rendered mask with the recorded one.
  int mask_interactions = 0;
  int mask_agreements = 0;
  double mask_iou_sum = 0.0;
  struct MaskRecord {
    int step = 0;
    std::string action;
    std::string target_id;    // the recorded object
    std::string target_type;  // its type ("" when the world does not hold it)
    std::string chosen_id;    // what the recorded mask selected ("" for none)
    std::string chosen_type;
    double iou = 0.0;
    // Pixel boxes [x0, y0, x1, y1] (inclusive; empty when no pixel) and pixel counts of
    // the recorded mask and of the recorded object's rendered mask.
    std::array<int, 4> recorded_box{0, 0, -1, -1};
    std::array<int, 4> rendered_box{0, 0, -1, -1};
    int recorded_pixels = 0;
    int rendered_pixels = 0;
    bool after_failure = false;  // an earlier action of the episode failed
  };
  std::vector<MaskRecord> mask_records;

  bool goal_success() const { return goal.satisfied(); }
};

// The episode's first interaction whose recorded mask selects another object than the
// recorded one (nullptr: none).
const ReplayEpisode::MaskRecord* first_disagreement(const ReplayEpisode& episode);

class Renderer;

// Replays one trajectory (which must have a plan) on its scene. With a renderer, targets
// are selected from the recorded masks by ALFRED's IoU rule on the rendered instance
// buffer (the renderer must have the asset's scene set); the trajectory must hold masks.
ReplayEpisode replay_trajectory(const SceneAsset& asset, const Trajectory& trajectory,
                                Renderer* renderer = nullptr);

// The Action an expert low action stands for (interactions by objectId).
Action expert_action(const LowAction& low);

struct ReplaySummary {
  int episodes = 0;
  int goal_successes = 0;
  long long goal_conditions_met = 0;
  long long goal_conditions_total = 0;
  long long moves = 0;
  long long move_successes = 0;
  long long interactions = 0;
  long long interaction_successes = 0;
  long long mask_interactions = 0;
  long long mask_agreements = 0;
  double mask_iou_sum = 0.0;

  void add(const ReplayEpisode& e);
  double mask_agreement() const;
  double mask_iou() const;
  double goal_success_rate() const;
  double gc() const;
  double nav_success_rate() const;
  double interaction_success_rate() const;
};

// The replay report as JSON: top-level figures, by room type, by failure reason (first
// failure of each episode, and all failures), and the failed episodes.
std::string replay_report_json(const std::string& split, InteractMode mode,
                               const std::vector<ReplayEpisode>& episodes, double seconds);

}  // namespace hlsm
