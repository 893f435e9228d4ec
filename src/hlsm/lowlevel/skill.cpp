#include "hlsm/lowlevel/skill.h"

namespace hlsm {

void NavigationMemory::record_move(const Cell& from, int heading, bool success) {
  if (success) {
    return;
  }
  const Cell target{from.x + kHeadingDx[heading], from.y + kHeadingDy[heading]};
  bumpers_.insert(target);
  auto& failed = failed_[from];
  failed[heading] = true;
  int count = 0;
  for (const bool f : failed) {
    count += f ? 1 : 0;
  }
  if (count >= 3) {
    failed.fill(false);
  }
}

std::array<bool, 4> NavigationMemory::failed_from(const Cell& c) const {
  const auto it = failed_.find(c);
  return it == failed_.end() ? std::array<bool, 4>{} : it->second;
}

std::vector<float> SkillContext::obstacles() const {
  std::vector<float> grid(affordances->begin() + kGridCells,
                          affordances->begin() + std::ptrdiff_t{2} * kGridCells);
  for (const Cell& b : memory->bumpers()) {
    if (in_grid(b.x, b.y)) {
      grid[cell_index(b)] = 1.0f;
    }
  }
  for (float& v : grid) {
    v = std::min(v, 1.0f);
  }
  const Cell me = agent();
  if (in_grid(me.x, me.y)) {
    grid[cell_index(me)] = 0.0f;
  }
  return grid;
}

std::vector<float> SkillContext::unobserved() const {
  std::vector<float> grid(kGridCells);
  for (int i = 0; i < kGridCells; ++i) {
    grid[i] = (*affordances)[i] > 0.5f ? 0.0f : 1.0f;
  }
  return grid;
}

SkillStep run_child(std::unique_ptr<Skill>* child, const SkillContext& context) {
  SkillStep step = (*child)->act(context);
  if (!step.running()) {
    child->reset();
  }
  return step;
}

}  // namespace hlsm
