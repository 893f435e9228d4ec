// The data rule: a scene asset is built from the floor plan's own data and the train
// split's annotations alone. Removing every valid and test trajectory leaves the built
// assets byte-identical, and every episode's initial world depends on its scene record
// alone. Needs the shared data (skips without it); builds the scenes once more (~40 s) beside
// the suite's shared cache.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/alfred/dataset.h"
#include "hlsm/core/paths.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/world/episode_setup.h"

#include "test_support.h"

namespace hlsm {
namespace {

namespace fs = std::filesystem;

// A view of the shared data that holds train's trajectories, the split file, the layouts
// and AI2-THOR's data, and nothing of the valid or test splits (symlinks, so the files'
// sizes and times, which the input stamp reads, stay the same).
void link_train_only_view(const fs::path& shared, const fs::path& view) {
  fs::create_directories(view / "alfred" / "json_2.1.0");
  fs::create_directory_symlink(shared / "alfred" / "json_2.1.0" / "train",
                               view / "alfred" / "json_2.1.0" / "train");
  fs::create_directory_symlink(shared / "alfred" / "splits", view / "alfred" / "splits");
  fs::create_directory_symlink(shared / "alfred" / "layouts", view / "alfred" / "layouts");
  fs::create_directory_symlink(shared / "ai2thor", view / "ai2thor");
}

std::vector<std::string> asset_files(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(DataRuleIntegration, AssetsBuiltWithoutTheEvaluationSplitsAreByteIdentical) {
  HLSM_REQUIRE_SHARED_DATA(shared);
  testing::TempDir tmp;
  const fs::path view = tmp.path() / "shared";
  link_train_only_view(shared, view);
  const std::string stamp = scene_input_stamp(shared);
  ASSERT_EQ(scene_input_stamp(view), stamp) << "the stamp reads more than train's data";

  const testing::SceneCache cache;
  const SceneLibrary library = SceneLibrary::open(shared, cache.path());
  build_scene_assets(view, tmp.path() / "train_only", stamp);
  const auto names = asset_files(library.directory());
  ASSERT_EQ(names, asset_files(tmp.path() / "train_only"));
  ASSERT_GE(names.size(), 120u);
  for (const std::string& name : names) {
    EXPECT_EQ(read_file(library.directory() / name), read_file(tmp.path() / "train_only" / name))
        << name << " differs when the valid and test splits are removed";
  }

  // Every episode of the evaluation splits starts from its scene record alone.
  const AlfredData data = AlfredData::open(shared / "alfred");
  for (const char* split : {"valid_seen", "valid_unseen"}) {
    const std::vector<Trajectory> trajectories = data.load_split(split);
    for (std::size_t i = 0; i < trajectories.size(); i += 25) {
      Trajectory without_plan = trajectories[i];
      without_plan.high_pddl.clear();
      without_plan.low_actions.clear();
      without_plan.pddl_params.reset();
      const SceneAsset& asset = library.scene(without_plan.scene.floor_plan);
      EXPECT_EQ(make_episode_world(asset, without_plan).to_json(),
                make_episode_world(asset, trajectories[i]).to_json())
          << trajectories[i].split_key;
    }
  }
}

}  // namespace
}  // namespace hlsm
