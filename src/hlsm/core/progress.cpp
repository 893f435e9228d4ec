#include "hlsm/core/progress.h"

#include <cstdio>
#include <utility>

#include <unistd.h>

namespace hlsm {

ProgressBar::ProgressBar(std::string label, std::size_t total)
    : label_(std::move(label)),
      total_(total),
      enabled_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(std::size_t done) {
  done_ = done;
  if (!enabled_) {
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ > std::chrono::milliseconds(100) || done_ == total_) {
    last_draw_ = now;
    draw();
  }
}

void ProgressBar::draw() {
  constexpr int kWidth = 30;
  const double fraction = total_ > 0 ? static_cast<double>(done_) / total_ : 1.0;
  const int filled = static_cast<int>(fraction * kWidth);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "\r%s [%s] %zu/%zu %.1fs%s%s", label_.c_str(), bar.c_str(), done_, total_,
               seconds, status_.empty() ? "" : " ", status_.c_str());
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (finished_) {
    return;
  }
  finished_ = true;
  if (enabled_) {
    draw();
    std::fputc('\n', stderr);
  }
}

}  // namespace hlsm
