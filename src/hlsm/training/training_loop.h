#pragma once
// The loop every training command runs (docs/training.md): steps until a target with a
// progress bar (loss, examples/s, ETA), a checkpoint with the loss curve (CSV and PNG)
// every few minutes and at the end, and a resume that keeps the curve up to the
// checkpoint's step.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hlsm/training/loss_curve.h"

namespace hlsm {

struct TrainingStep {
  double loss = 0.0;
  double examples = 0.0;  // what the step trained on (sentences, subgoals, frames)
  double seconds = 0.0;
};

struct TrainingLoop {
  std::string label;       // the progress bar's
  std::int64_t steps = 0;  // the target: steps done in all
  double checkpoint_minutes = 10.0;
  std::function<std::int64_t()> steps_done;
  std::function<TrainingStep()> step;
  // Writes the trainer's checkpoint (the loop writes the loss curve beside it).
  std::function<void()> save_checkpoint;
};

// "1h02m", "5m03s" or "42s".
std::string duration_text(double seconds);

// Runs `loop` from its current step to loop.steps; `points` (the curve so far) grows by a
// point a step; DIR/loss.csv and DIR/loss.png are rewritten at each checkpoint and at the
// end, after the trainer's own checkpoint.
void run_training_loop(const TrainingLoop& loop, const std::filesystem::path& dir,
                       std::vector<LossPoint>& points);

// The curve in DIR/loss.csv up to `step` (empty when there is none): a resumed run's.
std::vector<LossPoint> resumed_loss_curve(const std::filesystem::path& dir, std::int64_t step);

}  // namespace hlsm
