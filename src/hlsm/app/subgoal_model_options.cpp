#include "hlsm/app/subgoal_model_options.h"

#include <sstream>

#include "hlsm/core/error.h"
#include "hlsm/core/paths.h"

namespace hlsm {

SubgoalAblation parse_ablation(const std::string& text) {
  SubgoalAblation ablation;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item == "language") {
      ablation.language = true;
    } else if (item == "history") {
      ablation.history = true;
    } else if (item == "state") {
      ablation.state = true;
    } else if (!item.empty()) {
      throw Error("--ablate '" + item + "': expected language, history or state");
    }
  }
  return ablation;
}

std::filesystem::path subgoal_model_directory(const std::string& flag) {
  return flag.empty() ? models_directory() / "subgoals" : std::filesystem::path(flag);
}

}  // namespace hlsm
