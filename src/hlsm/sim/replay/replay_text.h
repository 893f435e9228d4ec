#pragma once
// The replay's figures for a person at a terminal (the JSON report holds them all): by room
// type, and each failed episode with what first went wrong.

#include <string>
#include <vector>

#include "hlsm/sim/replay/expert_replay.h"

namespace hlsm {

// Lines by room type (episodes, goal success, and by mask the agreement and IoU), then the
// failed episodes, at most `max_listed` of them, each with its first mask disagreement (by
// mask), else its first failed action.
std::string replay_report_text(InteractMode mode, const std::vector<ReplayEpisode>& episodes,
                               int max_listed = 20);

}  // namespace hlsm
