#include "hlsm/sim/render/frame_images.h"

#include <algorithm>
#include <array>
#include <map>

#include <nlohmann/json.hpp>

#include "hlsm/core/ontology.h"
#include "hlsm/core/paths.h"
#include "hlsm/core/png_image.h"

namespace hlsm {

std::vector<int> frame_classes(const World& world, const RenderedFrame& frame) {
  static const int wall = class_index("Wall");
  static const int floor = class_index("Floor");
  static const int ceiling = class_index("Ceiling");
  std::vector<int> classes(frame.instance.size(), kUnknownClass);
  for (std::size_t i = 0; i < frame.instance.size(); ++i) {
    const std::int32_t id = frame.instance[i];
    if (id > 0) {
      classes[i] = class_index(world.objects()[id - 1].type);
    } else if (id == kWallInstance) {
      classes[i] = wall;
    } else if (id == kFloorInstance) {
      classes[i] = floor;
    } else if (id == kCeilingInstance) {
      classes[i] = ceiling;
    }
  }
  return classes;
}

std::vector<std::uint8_t> depth_image(const RenderedFrame& frame) {
  std::vector<std::uint8_t> depth(frame.depth.size());
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const float d = frame.depth[i];
    depth[i] =
        d <= 0.0f ? 0 : static_cast<std::uint8_t>(255.0f * (1.0f - std::min(d, 5.0f) / 5.0f));
  }
  return depth;
}

std::vector<std::uint8_t> segmentation_image(const World& world, const RenderedFrame& frame) {
  const std::vector<int> classes = frame_classes(world, frame);
  std::vector<std::uint8_t> seg(classes.size() * 3);
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const auto c = class_color(classes[i]);
    seg[i * 3] = c[0];
    seg[i * 3 + 1] = c[1];
    seg[i * 3 + 2] = c[2];
  }
  return seg;
}

void write_frame_images(const World& world, const RenderedFrame& frame,
                        const std::filesystem::path& dir, const std::string& prefix) {
  write_png(dir / (prefix + "rgb.png"), frame.width, frame.height, 3, frame.rgb.data);
  write_png(dir / (prefix + "depth.png"), frame.width, frame.height, 1, depth_image(frame));
  write_png(dir / (prefix + "seg.png"), frame.width, frame.height, 3,
            segmentation_image(world, frame));

  // A legend: which object each instance is, and how many pixels it covers.
  std::map<std::int32_t, int> pixels;
  for (const std::int32_t id : frame.instance) {
    ++pixels[id];
  }
  nlohmann::json legend = nlohmann::json::array();
  for (const auto& [id, count] : pixels) {
    std::string name = id == kWallInstance      ? "Wall"
                       : id == kFloorInstance   ? "Floor"
                       : id == kCeilingInstance ? "Ceiling"
                       : id == kNoInstance      ? "nothing"
                                                : world.objects()[id - 1].id;
    legend.push_back({{"instance", id}, {"object", name}, {"pixels", count}});
  }
  write_file_atomically(dir / (prefix + "instances.json"), legend.dump(1) + "\n");
}

}  // namespace hlsm
