#pragma once
// The options naming the learned high level, shared by `hlsm eval` and `hlsm subgoals eval`.

#include <filesystem>
#include <string>

#include "hlsm/nn/subgoal_model.h"

namespace hlsm {

// `--ablate` text: empty, or a comma-separated list of language, history, state; throws
// hlsm::Error naming an unknown one.
SubgoalAblation parse_ablation(const std::string& text);

// `--subgoal-model` when given, else the shipped models/subgoals (models_directory()).
std::filesystem::path subgoal_model_directory(const std::string& flag);

}  // namespace hlsm
