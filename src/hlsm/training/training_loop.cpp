#include "hlsm/training/training_loop.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "hlsm/core/progress.h"

namespace hlsm {

std::string duration_text(double seconds) {
  const long long s = std::llround(seconds);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof(text), "%lldh%02lldm", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof(text), "%lldm%02llds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof(text), "%llds", s);
  }
  return text;
}

namespace {

void checkpoint(const TrainingLoop& loop, const std::filesystem::path& dir,
                const std::vector<LossPoint>& points) {
  loop.save_checkpoint();
  write_loss_csv(dir / "loss.csv", points);
  write_loss_png(dir / "loss.png", points);
}

}  // namespace

void run_training_loop(const TrainingLoop& loop, const std::filesystem::path& dir,
                       std::vector<LossPoint>& points) {
  const std::int64_t first = loop.steps_done();
  ProgressBar bar(loop.label, static_cast<std::size_t>(loop.steps));
  bar.update(static_cast<std::size_t>(first));
  double seconds = points.empty() ? 0.0 : points.back().seconds;
  double run_seconds = 0.0;
  double run_examples = 0.0;
  auto last_checkpoint = std::chrono::steady_clock::now();
  while (loop.steps_done() < loop.steps) {
    const TrainingStep step = loop.step();
    seconds += step.seconds;
    run_seconds += step.seconds;
    run_examples += step.examples;
    const std::int64_t done = loop.steps_done();
    points.push_back({done, step.loss, step.examples / step.seconds, seconds});
    const double rate = run_examples / run_seconds;
    const double eta = (loop.steps - done) * run_seconds / static_cast<double>(done - first);
    char status[96];
    std::snprintf(status, sizeof(status), "loss %.3f %.1f ex/s ETA %s", step.loss, rate,
                  duration_text(eta).c_str());
    bar.set_status(status);
    bar.update(static_cast<std::size_t>(done));
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_checkpoint).count() >=
        loop.checkpoint_minutes * 60.0) {
      checkpoint(loop, dir, points);
      last_checkpoint = now;
      std::printf("checkpoint at step %lld: loss %.4f, %.1f examples/s\n",
                  static_cast<long long>(done), step.loss, rate);
      std::fflush(stdout);
    }
  }
  bar.finish();
  checkpoint(loop, dir, points);
}

std::vector<LossPoint> resumed_loss_curve(const std::filesystem::path& dir, std::int64_t step) {
  std::vector<LossPoint> points;
  if (std::filesystem::is_regular_file(dir / "loss.csv")) {
    for (const LossPoint& p : read_loss_csv(dir / "loss.csv")) {
      if (p.step <= step) {
        points.push_back(p);
      }
    }
  }
  return points;
}

}  // namespace hlsm
