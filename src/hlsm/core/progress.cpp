#include "hlsm/core/progress.h"

#include <cstdio>
#include <utility>

#include <unistd.h>

namespace hlsm {

ProgressBar::ProgressBar(std::string label, std::size_t total)
    : label_(std::move(label)),
      total_(total),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(std::size_t done) {
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  if (!terminal_) {
    if (now - last_draw_ >= std::chrono::seconds(60)) {
      last_draw_ = now;
      draw();
    }
    return;
  }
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
  std::fprintf(stderr, "%s%s [%s] %zu/%zu %.1fs%s%s%s", terminal_ ? "\r" : "", label_.c_str(),
               bar.c_str(), done_, total_, seconds, status_.empty() ? "" : " ", status_.c_str(),
               terminal_ ? "" : "\n");
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (finished_) {
    return;
  }
  finished_ = true;
  if (terminal_) {
    draw();
    std::fputc('\n', stderr);
  }
}

}  // namespace hlsm
