#pragma once
// The pictures of a sampled evaluation episode: its frame strip, the final top-down map with
// the path taken (start green, end red), and the last value function of the planner.

#include <filesystem>
#include <string>

#include "hlsm/agent/hierarchical_agent.h"
#include "hlsm/eval/episode_runner.h"
#include "hlsm/eval/report.h"

namespace hlsm {

// Writes DIR/episodes/<stem>_{strip,map,value}.png; the paths in the result are relative
// to DIR.
EpisodePictures write_episode_pictures(const std::filesystem::path& dir, const std::string& stem,
                                       std::size_t episode, const EpisodeTrace& trace,
                                       const HierarchicalAgent& agent);

}  // namespace hlsm
