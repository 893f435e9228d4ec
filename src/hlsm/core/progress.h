#pragma once
// A progress bar on standard error for long work. On a terminal it redraws in place; into
// a log (a background run) it writes a line a minute, so short runs and CI output stay
// clean and a long run's log still shows where it is.

#include <chrono>
#include <cstddef>
#include <string>
#include <utility>

namespace hlsm {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::size_t total);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Sets the number of items done; redraws at most every 100 ms.
  void update(std::size_t done);
  // Text drawn after the counts (a loss, a rate, an ETA), from the next redraw on.
  void set_status(std::string status) { status_ = std::move(status); }
  void finish();

 private:
  void draw();

  std::string label_;
  std::string status_;
  std::size_t total_;
  std::size_t done_ = 0;
  bool terminal_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace hlsm
