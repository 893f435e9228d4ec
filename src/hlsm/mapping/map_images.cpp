#include "hlsm/mapping/map_images.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "hlsm/core/paths.h"
#include "hlsm/core/png_image.h"

namespace hlsm {

namespace {

int strongest_class(const float* v) {
  return static_cast<int>(std::max_element(v, v + kNumClasses) - v);
}

// Image pixel (row, col) of map column (x, y): +x up, +y left.
void put_block(std::vector<std::uint8_t>* img, int width, int x, int y, int scale,
               const std::array<std::uint8_t, 3>& c) {
  const int row0 = (kMapX - 1 - x) * scale;
  const int col0 = (kMapY - 1 - y) * scale;
  for (int r = 0; r < scale; ++r) {
    for (int q = 0; q < scale; ++q) {
      const std::size_t p = (static_cast<std::size_t>(row0 + r) * width + col0 + q) * 3;
      (*img)[p] = c[0];
      (*img)[p + 1] = c[1];
      (*img)[p + 2] = c[2];
    }
  }
}

}  // namespace

void mark_column(std::vector<std::uint8_t>* image, int scale, int x, int y,
                 const std::array<std::uint8_t, 3>& colour) {
  if (x >= 0 && x < kMapX && y >= 0 && y < kMapY) {
    put_block(image, kMapY * scale, x, y, scale, colour);
  }
}

std::vector<std::uint8_t> grid_heat_image(const std::vector<float>& grid, int scale) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(kMapX) * kMapY * scale * scale * 3, 0);
  if (grid.size() != static_cast<std::size_t>(kMapX) * kMapY) {
    return img;
  }
  const auto [lo, hi] = std::minmax_element(grid.begin(), grid.end());
  const float range = std::max(*hi - *lo, 1e-6f);
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      const float t = (grid[static_cast<std::size_t>(x) * kMapY + y] - *lo) / range;
      const std::array<std::uint8_t, 3> c = {static_cast<std::uint8_t>(255.0f * t),
                                             static_cast<std::uint8_t>(40.0f + 200.0f * t),
                                             static_cast<std::uint8_t>(120.0f * (1.0f - t))};
      put_block(&img, kMapY * scale, x, y, scale, c);
    }
  }
  return img;
}

std::vector<std::uint8_t> frame_strip_row(const Image& rgb, const Percept& percept,
                                          const VoxelMap& map) {
  constexpr int kSize = 300;
  std::vector<std::uint8_t> row(static_cast<std::size_t>(kStripWidth) * kSize * 3, 0);
  // The map panel shows the observed part of the map (a square of at least 16 cells), as
  // large as the panel allows, map +x up.
  const auto top = top_down_image(map, 1);  // 61 x 61, row = 60 - x, column = 60 - y
  int lo_r = kMapX;
  int hi_r = -1;
  int lo_c = kMapY;
  int hi_c = -1;
  for (int r = 0; r < kMapX; ++r) {
    for (int c = 0; c < kMapY; ++c) {
      const std::uint8_t* p = &top[(static_cast<std::size_t>(r) * kMapY + c) * 3];
      if (p[0] != 0 || p[1] != 0 || p[2] != 0) {
        lo_r = std::min(lo_r, r);
        hi_r = std::max(hi_r, r);
        lo_c = std::min(lo_c, c);
        hi_c = std::max(hi_c, c);
      }
    }
  }
  if (hi_r < 0) {
    lo_r = lo_c = 0;
    hi_r = kMapX - 1;
    hi_c = kMapY - 1;
  }
  const int side = std::max({hi_r - lo_r + 1, hi_c - lo_c + 1, 16});
  const int r0 = std::clamp((lo_r + hi_r + 1 - side) / 2, 0, kMapX - side);
  const int c0 = std::clamp((lo_c + hi_c + 1 - side) / 2, 0, kMapY - side);
  constexpr int kPanel = 280;
  const int pixels = percept.width * percept.height;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const int i = y * kSize + x;
      std::uint8_t* out = &row[(static_cast<std::size_t>(y) * kStripWidth + x) * 3];
      if (rgb.width == kSize && rgb.height == kSize && rgb.channels == 3) {
        for (int c = 0; c < 3; ++c) {
          out[c] = rgb.data[static_cast<std::size_t>(i) * 3 + c];
        }
      }
      if (percept.width == kSize && percept.height == kSize && i < pixels) {
        int best = -1;
        float p = 0.0f;
        for (int k = percept.offsets[i]; k < percept.offsets[i + 1]; ++k) {
          if (percept.probabilities[k] > p) {
            p = percept.probabilities[k];
            best = percept.classes[k];
          }
        }
        const auto colour = class_color(best >= 0 ? best : kUnknownClass);
        const float d = percept.depth[i];
        const auto grey = static_cast<std::uint8_t>(
            d <= 0.0f ? 0.0f : 255.0f * (1.0f - std::min(d, 5.0f) / 5.0f));
        for (int c = 0; c < 3; ++c) {
          out[900 + c] = colour[c];
          out[1800 + c] = grey;
        }
      }
      const int ty = y - (kSize - kPanel) / 2;
      const int tx = x - (kSize - kPanel) / 2;
      if (ty >= 0 && ty < kPanel && tx >= 0 && tx < kPanel) {
        const int r = r0 + ty * side / kPanel;
        const int q = c0 + tx * side / kPanel;
        for (int c = 0; c < 3; ++c) {
          out[2700 + c] = top[(static_cast<std::size_t>(r) * kMapY + q) * 3 + c];
        }
      }
    }
  }
  return row;
}

void write_top_down_png(const VoxelMap& map, const std::filesystem::path& path, int scale) {
  write_png(path, kMapY * scale, kMapX * scale, 3, top_down_image(map, scale));
}

std::vector<std::uint8_t> top_down_image(const VoxelMap& map, int scale) {
  const int width = kMapY * scale;
  const int height = kMapX * scale;
  std::vector<std::uint8_t> img(static_cast<std::size_t>(width) * height * 3, 0);
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      bool observed = false;
      int best = -1;
      for (int z = kMapZ - 1; z >= 0 && best < 0; --z) {
        observed = observed || map.observed(x, y, z);
        const float* v = map.values(x, y, z);
        const int c = strongest_class(v);
        // Skip the ceiling so the room's contents show from above.
        if (v[c] > 0.5f && c != class_index("Ceiling")) {
          best = c;
        }
      }
      if (best >= 0) {
        put_block(&img, width, x, y, scale, class_color(best));
      } else if (observed) {
        put_block(&img, width, x, y, scale, {60, 60, 60});
      }
    }
  }
  return img;
}

void write_affordance_png(const VoxelMap& map, const std::filesystem::path& path, int scale) {
  const auto a = map.affordances();
  const int tile = kMapY * scale;
  const int width = (tile + 2) * kNumAffordances;
  const int height = kMapX * scale;
  std::vector<std::uint8_t> img(static_cast<std::size_t>(width) * height, 0);
  for (int c = 0; c < kNumAffordances; ++c) {
    for (int x = 0; x < kMapX; ++x) {
      for (int y = 0; y < kMapY; ++y) {
        const float value = a[(static_cast<std::size_t>(c) * kMapX + x) * kMapY + y];
        const auto g = static_cast<std::uint8_t>(255.0f * std::clamp(value, 0.0f, 1.0f));
        for (int r = 0; r < scale; ++r) {
          for (int q = 0; q < scale; ++q) {
            const int row = (kMapX - 1 - x) * scale + r;
            const int col = c * (tile + 2) + (kMapY - 1 - y) * scale + q;
            img[static_cast<std::size_t>(row) * width + col] = g;
          }
        }
      }
    }
  }
  write_png(path, width, height, 1, img);
}

void write_voxel_ply(const VoxelMap& map, const std::filesystem::path& path) {
  std::ostringstream body;
  int count = 0;
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      for (int z = 0; z < kMapZ; ++z) {
        const float* v = map.values(x, y, z);
        const int c = strongest_class(v);
        if (v[c] <= 0.5f) {
          continue;
        }
        const Vec3 p = VoxelMap::voxel_center(x, y, z);
        const auto rgb = class_color(c);
        body << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << int(rgb[0]) << ' ' << int(rgb[1])
             << ' ' << int(rgb[2]) << '\n';
        ++count;
      }
    }
  }
  std::ostringstream ply;
  ply << "ply\nformat ascii 1.0\ncomment hlsm voxel map: voxel centres (metres, map frame, z "
         "up), coloured by class\nelement vertex "
      << count
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty "
         "uchar green\nproperty uchar blue\nend_header\n"
      << body.str();
  write_file_atomically(path, ply.str());
}

}  // namespace hlsm
