#pragma once
// The compiled scenes, cached on disk. The cache lives in <cache>/scenes/<stamp>/, where
// the stamp identifies the inputs (train's trajectories, the split file, the layouts and
// AI2-THOR's files by path, size and modification time, and the builder's version): changed inputs
// give a new stamp, so stale assets are never read, and are rebuilt on first use.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hlsm/sim/scene/scene_asset.h"

namespace hlsm {

// The cache directory: the flag, then $XDG_CACHE_HOME/hlsm, then ~/.cache/hlsm.
std::filesystem::path cache_directory(const std::string& flag = "");

// A stamp of the scene builder's inputs under `shared_dir`.
std::string scene_input_stamp(const std::filesystem::path& shared_dir);

using BuildProgress = std::function<void(std::size_t done, std::size_t total)>;

// Builds every floor plan's asset (or those in `only`) into `out_dir`, writing each file
// atomically and index.json last. Returns the floor plans built.
std::vector<std::string> build_scene_assets(const std::filesystem::path& shared_dir,
                                            const std::filesystem::path& out_dir,
                                            const std::string& stamp,
                                            const std::vector<std::string>& only = {},
                                            const BuildProgress& progress = {});

class SceneLibrary {
 public:
  // Opens (building if needed, or if `rebuild`) the cache for the data in `shared_dir`.
  static SceneLibrary open(const std::filesystem::path& shared_dir,
                           const std::filesystem::path& cache_dir, bool rebuild = false,
                           const BuildProgress& progress = {});
  // Loads assets from one directory as they are (tests, tools).
  static SceneLibrary from_directory(const std::filesystem::path& dir, const std::string& stamp);

  // The asset of `floor_plan`; throws hlsm::Error for an unknown floor plan and DataError for
  // a malformed or stale file.
  const SceneAsset& scene(const std::string& floor_plan) const;
  const std::filesystem::path& directory() const { return dir_; }
  const std::string& stamp() const { return stamp_; }
  std::vector<std::string> floor_plans() const;

 private:
  std::filesystem::path dir_;
  std::string stamp_;
  mutable std::map<std::string, std::shared_ptr<const SceneAsset>> loaded_;
};

}  // namespace hlsm
