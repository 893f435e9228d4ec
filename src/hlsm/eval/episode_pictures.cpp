#include "hlsm/eval/episode_pictures.h"

#include "hlsm/core/png_image.h"
#include "hlsm/mapping/map_images.h"

namespace hlsm {

EpisodePictures write_episode_pictures(const std::filesystem::path& dir, const std::string& stem,
                                       std::size_t episode, const EpisodeTrace& trace,
                                       const HierarchicalAgent& agent) {
  constexpr int kScale = 6;
  const std::filesystem::path sub = dir / "episodes";
  std::filesystem::create_directories(sub);
  EpisodePictures pictures;
  pictures.episode = episode;
  if (!trace.strip.empty()) {
    const int rows = static_cast<int>(trace.strip.size() / (std::size_t{kStripWidth} * 3));
    write_png(sub / (stem + "_strip.png"), kStripWidth, rows, 3, trace.strip);
    pictures.images.push_back("episodes/" + stem + "_strip.png");
    pictures.captions.push_back("every " + std::to_string(trace.strip_every) +
                                "th step: RGB | segmentation | depth | map");
  }
  std::vector<std::uint8_t> map = top_down_image(agent.map(), kScale);
  const auto& path = agent.path();
  for (const Cell& c : path) {
    mark_column(&map, kScale, c.x, c.y, {255, 255, 255});
  }
  if (!path.empty()) {
    mark_column(&map, kScale, path.front().x, path.front().y, {0, 200, 0});
    mark_column(&map, kScale, path.back().x, path.back().y, {230, 0, 0});
  }
  write_png(sub / (stem + "_map.png"), kMapY * kScale, kMapX * kScale, 3, map);
  pictures.images.push_back("episodes/" + stem + "_map.png");
  pictures.captions.emplace_back("final map, path in white (start green, end red); map +x is up");
  if (!agent.planner().values().empty()) {
    write_png(sub / (stem + "_value.png"), kMapY * kScale, kMapX * kScale, 3,
              grid_heat_image(agent.planner().values(), kScale));
    pictures.images.push_back("episodes/" + stem + "_value.png");
    pictures.captions.emplace_back("the planner's last value function (dark low, yellow high)");
  }
  return pictures;
}

}  // namespace hlsm
