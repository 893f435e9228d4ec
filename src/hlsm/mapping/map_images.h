#pragma once
// Pictures of the voxel map: the top-down semantic map, the observed mask and the
// affordance channels as PNG, and the voxels as a coloured point cloud (PLY) that opens in
// a standard viewer (MeshLab, CloudCompare, Blender).

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "hlsm/env/observation.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm {

// Top-down: each column shows the class of its highest voxel with data (structure
// classes under objects), 61x61 scaled by `scale`; unobserved columns black, observed
// empty ones grey. Map +x points up, +y (left) points left.
void write_top_down_png(const VoxelMap& map, const std::filesystem::path& path, int scale = 6);
// The same picture as RGB pixels, (61 * scale) x (61 * scale).
std::vector<std::uint8_t> top_down_image(const VoxelMap& map, int scale);
// The 7 affordance channels side by side as grey images (values clamped to [0, 1]).
void write_affordance_png(const VoxelMap& map, const std::filesystem::path& path, int scale = 4);
// Paints map column (x, y) of a top-down picture (width 61 * scale) in `colour`.
void mark_column(std::vector<std::uint8_t>* image, int scale, int x, int y,
                 const std::array<std::uint8_t, 3>& colour);
// A 61x61 grid ([x][y], as the affordances) as a heat map, (61 * scale)^2 RGB: low values
// dark blue, high ones yellow, scaled between the grid's minimum and maximum.
std::vector<std::uint8_t> grid_heat_image(const std::vector<float>& grid, int scale);

// One row of a frame strip, 1200 x 300 RGB: the RGB frame | the percept's segmentation
// (strongest class per pixel) | its depth (grey, near is bright, 0-5 m) | the map so far.
inline constexpr int kStripWidth = 4 * 300;
std::vector<std::uint8_t> frame_strip_row(const Image& rgb, const Percept& percept,
                                          const VoxelMap& map);

// Every voxel with a class value > 0.5, at its centre, coloured by its strongest class.
void write_voxel_ply(const VoxelMap& map, const std::filesystem::path& path);

}  // namespace hlsm
