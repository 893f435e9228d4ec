#pragma once
// The loss curve of a training run: a CSV (step, loss, examples/s, seconds) and a line plot
// PNG (axes and the curve, no text), both rewritten whole at each checkpoint.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace hlsm {

struct LossPoint {
  std::int64_t step = 0;           // optimiser steps done, counting from 1
  double loss = 0.0;               // the batch's MLM loss
  double examples_per_second = 0;  // this step's throughput
  double seconds = 0.0;            // training time since the run's first step (resumes add up)
};

// Writes "step,loss,examples_per_second,seconds" and one row per point, atomically.
void write_loss_csv(const std::filesystem::path& path, const std::vector<LossPoint>& points);

// Reads a file write_loss_csv wrote; throws DataError naming the file and line when a row
// is malformed.
std::vector<LossPoint> read_loss_csv(const std::filesystem::path& path);

// Draws the loss against the step on a white `width` x `height` image: black axes from 0,
// the curve in blue; written atomically (write_png).
void write_loss_png(const std::filesystem::path& path, const std::vector<LossPoint>& points,
                    int width = 640, int height = 400);

}  // namespace hlsm
