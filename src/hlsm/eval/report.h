#pragma once
// The human-readable report of an evaluation (`hlsm eval --report DIR`): an index page with
// the overall and per-task-type table, the failure categories, and for a sample of episodes
// their pictures (frame strip, top-down map with the path taken, the value function), which
// the runner writes into DIR/episodes/ beforehand.

#include <filesystem>
#include <string>
#include <vector>

#include "hlsm/eval/episode_result.h"

namespace hlsm {

// The pictures of one sampled episode, as paths relative to the report directory.
struct EpisodePictures {
  std::size_t episode = 0;          // index into EvalRun::episodes
  std::vector<std::string> images;  // PNGs, in display order
  std::vector<std::string> captions;
};

// Writes DIR/report.md and DIR/index.html (both atomically) for the run.
void write_report(const std::filesystem::path& dir, const EvalRun& run,
                  const std::vector<EpisodePictures>& pictures);

}  // namespace hlsm
