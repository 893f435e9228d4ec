#pragma once
// The high-level controller pi_H (paper §4.3): from the state representation and the
// subgoal history, the next subgoal (type, argument class, 3D argument mask).

#include <vector>

#include "hlsm/core/random.h"
#include "hlsm/mapping/subgoal.h"
#include "hlsm/mapping/subgoal_history.h"
#include "hlsm/mapping/voxel_map.h"

namespace hlsm {

struct HighLevelInput {
  const VoxelMap* map = nullptr;
  const Inventory* inventory = nullptr;
  const SubgoalHistory* history = nullptr;
};

class HighLevelController {
 public:
  virtual ~HighLevelController() = default;
  // The next subgoal; a Stop subgoal ends the episode.
  virtual Subgoal next(const HighLevelInput& input, Rng& rng) = 0;
  // The argument mask of `subgoal` on the map as it is now: the low level asks again while
  // it explores, until the mask holds something.
  virtual std::vector<float> argument_mask(const Subgoal& subgoal, const VoxelMap& map) const = 0;
  // The outcome of the subgoal last returned by next(): a failed one is dropped and the
  // next call plans again.
  virtual void finished(const Subgoal& subgoal, bool passed) = 0;
};

}  // namespace hlsm
