#include "hlsm/training/loss_curve.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"
#include "hlsm/core/png_image.h"

namespace hlsm {
namespace {

// An RGB canvas with Bresenham lines, for the plot.
struct Canvas {
  int width;
  int height;
  std::vector<std::uint8_t> pixels;

  Canvas(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3, 255) {}

  void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    if (x < 0 || y < 0 || x >= width || y >= height) {
      return;
    }
    std::uint8_t* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 3];
    p[0] = r;
    p[1] = g;
    p[2] = b;
  }

  void line(int x0, int y0, int x1, int y1, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const int dx = std::abs(x1 - x0);
    const int dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1;
    const int sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for (;;) {
      set(x0, y0, r, g, b);
      if (x0 == x1 && y0 == y1) {
        return;
      }
      const int e2 = 2 * err;
      if (e2 >= dy) {
        err += dy;
        x0 += sx;
      }
      if (e2 <= dx) {
        err += dx;
        y0 += sy;
      }
    }
  }
};

}  // namespace

void write_loss_csv(const std::filesystem::path& path, const std::vector<LossPoint>& points) {
  std::string text = "step,loss,examples_per_second,seconds\n";
  char row[128];
  for (const LossPoint& p : points) {
    std::snprintf(row, sizeof(row), "%lld,%.6f,%.3f,%.3f\n", static_cast<long long>(p.step), p.loss,
                  p.examples_per_second, p.seconds);
    text += row;
  }
  write_file_atomically(path, text);
}

std::vector<LossPoint> read_loss_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw DataError(path.string(), "", "cannot read");
  }
  std::vector<LossPoint> points;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1 || line.empty()) {
      continue;  // the header
    }
    LossPoint p;
    long long step = 0;
    if (std::sscanf(line.c_str(), "%lld,%lf,%lf,%lf", &step, &p.loss, &p.examples_per_second,
                    &p.seconds) != 4) {
      throw DataError(path.string(), "line " + std::to_string(number),
                      "expected step,loss,examples_per_second,seconds");
    }
    p.step = step;
    points.push_back(p);
  }
  return points;
}

void write_loss_png(const std::filesystem::path& path, const std::vector<LossPoint>& points,
                    int width, int height) {
  Canvas canvas(width, height);
  const int margin = 20;
  const int left = margin;
  const int bottom = height - margin;
  const int right = width - margin;
  const int top = margin;
  canvas.line(left, bottom, right, bottom, 0, 0, 0);  // the step axis
  canvas.line(left, bottom, left, top, 0, 0, 0);      // the loss axis, from 0
  double max_loss = 0.0;
  std::int64_t max_step = 1;
  for (const LossPoint& p : points) {
    if (std::isfinite(p.loss)) {
      max_loss = std::max(max_loss, p.loss);
    }
    max_step = std::max(max_step, p.step);
  }
  max_loss = max_loss > 0.0 ? max_loss : 1.0;
  auto x_of = [&](std::int64_t step) {
    return left +
           static_cast<int>(std::lround(static_cast<double>(step) / max_step * (right - left)));
  };
  auto y_of = [&](double loss) {
    const double clamped = std::isfinite(loss) ? std::clamp(loss, 0.0, max_loss) : max_loss;
    return bottom - static_cast<int>(std::lround(clamped / max_loss * (bottom - top)));
  };
  for (std::size_t i = 1; i < points.size(); ++i) {
    canvas.line(x_of(points[i - 1].step), y_of(points[i - 1].loss), x_of(points[i].step),
                y_of(points[i].loss), 30, 80, 200);
  }
  if (points.size() == 1) {
    canvas.set(x_of(points[0].step), y_of(points[0].loss), 30, 80, 200);
  }
  write_png(path, width, height, 3, canvas.pixels);
}

}  // namespace hlsm
