#include "hlsm/lowlevel/value_iteration_planner.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// What this follows from the original (valtsblukis/hlsm,
// lgp/models/alfred/handcoded_skills/go_to.py, ValueIterationNetwork3D): every action has a
// 3x3 kernel of 0.01 with 0.92 on its intended cell (Stop's on the centre); a sweep takes
// V = max_a Q, convolves it with each kernel and scales by gamma, adds an intermediate
// reward of -0.02 x unobserved(current cell), and replaces Q by the terminal reward wherever
// that is non-zero: -0.9 x obstacle for every action, plus 0.001 + 1.0 x goal for Stop (so
// Stop always ends the episode). It runs 2 x 61 sweeps from Q = 0 and reads the argmax of
// the last Q at the agent's cell; a move that already failed there has 10 subtracted.
//
// Speed: the max over the four moves needs only the largest neighbour value, because a
// move's Q, bias + scale x (0.91 V(next) + 0.01 S) with S the 3x3 sum of V, grows with
// V(next) (scale >= 0). S comes from separable row sums, so a sweep is a few flat, branch-free
// loops over a padded 63x63 array.

namespace hlsm {

namespace {

constexpr int kPad = kMapY + 2;              // padded row length
constexpr int kPadded = (kMapX + 2) * kPad;  // padded cells
constexpr float kDirectWeight = ValueIterationPlanner::kIntendedProbability -
                                ValueIterationPlanner::kNeighbourProbability;  // 0.91
// An outside cell is a goal-less obstacle: Stop (0.001 - 0.9) beats a move (-0.9).
constexpr float kOutsideValue =
    ValueIterationPlanner::kStopReward + ValueIterationPlanner::kObstacleReward;

inline int padded_index(int x, int y) {
  return (x + 1) * kPad + (y + 1);
}

// Offsets in the padded array of the cell one step along each heading (grid.h order).
constexpr std::array<int, 4> kStepOffset = {kPad, 1, -kPad, -1};

void check_size(const std::vector<float>& map, const char* field) {
  if (map.size() != static_cast<std::size_t>(kGridCells)) {
    throw std::invalid_argument(std::string("NavigationProblem.") + field + " has " +
                                std::to_string(map.size()) + " values; expected " +
                                std::to_string(kGridCells) + " (61x61)");
  }
}

// Row sums r(x, y) = V(x, y) + (V(x, y-1) + V(x, y+1)) for every padded row, interior y.
// Adding the outer pair first keeps mirror-image problems exactly mirrored in float, so
// their ties are exact ties.
void row_sums(const float* v, float* r) {
  for (int px = 0; px < kMapX + 2; ++px) {
    const float* row = v + static_cast<std::ptrdiff_t>(px) * kPad;
    float* out = r + static_cast<std::ptrdiff_t>(px) * kPad;
    for (int y = 1; y <= kMapY; ++y) {
      out[y] = row[y] + (row[y - 1] + row[y + 1]);
    }
  }
}

}  // namespace

void ValueIterationPlanner::plan(const NavigationProblem& problem) {
  check_size(problem.obstacle, "obstacle");
  check_size(problem.goal, "goal");
  check_size(problem.unobserved, "unobserved");

  stop_q_.resize(kGridCells);
  move_bias_.resize(kGridCells);
  move_scale_.resize(kGridCells);
  for (int i = 0; i < kGridCells; ++i) {
    const float o = std::clamp(problem.obstacle[i], 0.0f, 1.0f);
    // Stop is terminal: it pays the stop and goal rewards, and the obstacle reward too.
    stop_q_[i] = kStopReward + kGoalReward * problem.goal[i] + kObstacleReward * o;
    // A move: with weight o the terminal obstacle outcome, else a discounted step that
    // costs 0.02 per unit of unobservedness of the cell it starts from.
    move_bias_[i] =
        kObstacleReward * o + (1.0f - o) * kUnobservedStepReward * problem.unobserved[i];
    move_scale_[i] = (1.0f - o) * kGamma;
  }

  padded_.assign(kPadded, kOutsideValue);
  for (int x = 0; x < kMapX; ++x) {
    std::fill_n(padded_.begin() + padded_index(x, 0), kMapY, 0.0f);
  }
  next_ = padded_;
  row_sums_.assign(kPadded, 0.0f);

  const float* stop = stop_q_.data();
  const float* bias = move_bias_.data();
  const float* scale = move_scale_.data();
  for (int it = 0; it < kIterations; ++it) {
    // The last sweep reads padded_ and row_sums_ as q() will: keep them, write next_.
    const float* v = padded_.data();
    float* r = row_sums_.data();
    float* out = next_.data();
    row_sums(v, r);
    for (int x = 0; x < kMapX; ++x) {
      const int p0 = padded_index(x, 0);
      const float* vc = v + p0;
      const float* vn = vc + kPad;
      const float* vs = vc - kPad;
      const float* rc = r + p0;
      const float* rn = rc + kPad;
      const float* rs = rc - kPad;
      const int c0 = cell_index(x, 0);
      float* row_out = out + p0;
      for (int y = 0; y < kMapY; ++y) {
        const float s = rc[y] + (rs[y] + rn[y]);
        const float best_next = std::max(std::max(vn[y], vc[y + 1]), std::max(vs[y], vc[y - 1]));
        const float move =
            bias[c0 + y] + scale[c0 + y] * (kDirectWeight * best_next + kNeighbourProbability * s);
        row_out[y] = std::max(stop[c0 + y], move);
      }
    }
    if (it + 1 < kIterations) {
      std::swap(padded_, next_);
    }
  }

  values_.resize(kGridCells);
  for (int x = 0; x < kMapX; ++x) {
    std::copy_n(next_.begin() + padded_index(x, 0), kMapY, values_.begin() + cell_index(x, 0));
  }
}

float ValueIterationPlanner::q(const Cell& c, GridAction a) const {
  if (values_.size() != static_cast<std::size_t>(kGridCells)) {
    throw std::logic_error("ValueIterationPlanner::q before plan");
  }
  if (!in_grid(c.x, c.y)) {
    throw std::out_of_range("ValueIterationPlanner::q: cell (" + std::to_string(c.x) + ", " +
                            std::to_string(c.y) + ") is outside the grid");
  }
  const int i = cell_index(c);
  if (a == GridAction::kStop) {
    return stop_q_[i];
  }
  // The same arithmetic, in the same order, as the last sweep.
  const int p = padded_index(c.x, c.y);
  const float s = row_sums_[p] + (row_sums_[p - kPad] + row_sums_[p + kPad]);
  const float next = padded_[p + kStepOffset[static_cast<int>(a)]];
  return move_bias_[i] + move_scale_[i] * (kDirectWeight * next + kNeighbourProbability * s);
}

GridAction ValueIterationPlanner::best_action(const Cell& c,
                                              const std::array<bool, 4>& failed) const {
  GridAction best = GridAction::kStop;
  float best_q = 0.0f;
  for (int a = 0; a < kNumGridActions; ++a) {
    float qa = q(c, static_cast<GridAction>(a));
    if (a < 4 && failed[a]) {
      qa += kFailedActionPenalty;
    }
    // Strictly greater: the first of equal actions wins, Stop last.
    if (a == 0 || qa > best_q) {
      best = static_cast<GridAction>(a);
      best_q = qa;
    }
  }
  return best;
}

}  // namespace hlsm
