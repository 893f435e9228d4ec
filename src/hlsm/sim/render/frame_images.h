#pragma once
// Rendered frames as pictures: RGB, depth (grey, near is bright, 0-5 m) and segmentation
// (a colour per class), written as PNG.

#include <filesystem>
#include <string>

#include "hlsm/sim/render/renderer.h"

namespace hlsm {

// The class of every pixel of a frame (structure ids map to Wall, Floor, Ceiling).
std::vector<int> frame_classes(const World& world, const RenderedFrame& frame);

// The segmentation as RGB (a colour per class) and the depth as grey, row-major.
std::vector<std::uint8_t> segmentation_image(const World& world, const RenderedFrame& frame);
std::vector<std::uint8_t> depth_image(const RenderedFrame& frame);

// Writes <prefix>rgb.png, <prefix>depth.png and <prefix>seg.png into `dir`.
void write_frame_images(const World& world, const RenderedFrame& frame,
                        const std::filesystem::path& dir, const std::string& prefix);

}  // namespace hlsm
