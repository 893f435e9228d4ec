#include "hlsm/perception/oracle_perception.h"

#include "hlsm/core/error.h"

namespace hlsm {

Percept OraclePerception::perceive(const Observation& observation, int /*argument_class*/) {
  if (!observation.depth || !observation.segmentation) {
    throw Error("oracle perception needs the environment's ground-truth depth and segmentation");
  }
  const std::vector<std::int16_t>& seg = *observation.segmentation;
  const std::vector<int> labels(seg.begin(), seg.end());
  return Percept::from_labels(*observation.depth, labels, observation.rgb.width,
                              observation.rgb.height);
}

std::unique_ptr<Perception> make_perception(const std::string& mode) {
  if (mode == "oracle") {
    return std::make_unique<OraclePerception>();
  }
  if (mode == "learned" || mode == "oracle-depth" || mode == "oracle-segmentation") {
    throw Error("perception '" + mode +
                "' needs the learned segmentation and depth networks, which are not trained "
                "yet; use --perception oracle");
  }
  throw Error("unknown perception mode '" + mode +
              "' (expected oracle, oracle-depth, oracle-segmentation or learned)");
}

}  // namespace hlsm
