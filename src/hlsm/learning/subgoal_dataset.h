#pragma once
// The subgoal dataset (reference §6): one example per interaction of the train split's
// expert plans, and one for the Stop ending each, collected by replaying the experts with
// oracle perception (rollouts with a failed action skipped). It is cached in
// <cache>/datasets/subgoals/<stamp>.bin, the stamp naming its inputs (the scene stamp and
// the dataset code's version), so that changed inputs give a new file, built on first use.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hlsm/alfred/dataset.h"
#include "hlsm/learning/subgoal_example.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/render/renderer.h"

namespace hlsm {

// The version of what the dataset's code collects: bump it when that changes.
inline constexpr int kSubgoalDatasetVersion = 1;
// The version of the file's layout (subgoal_dataset_file.cpp).
inline constexpr int kSubgoalFileFormat = 2;

struct SubgoalDataset {
  std::string stamp;
  std::size_t limit = 0;         // 0: the whole split
  std::size_t trajectories = 0;  // replayed
  std::size_t skipped = 0;       // of those, with a failed action (no examples)
  std::vector<SubgoalExample> examples;
};

// The dataset's input stamp: the scene stamp of `shared_dir` and kSubgoalDatasetVersion,
// then "-<split>" for an evaluation split's (valid_seen, valid_unseen). Training reads only
// train's stamp; the valid splits' datasets measure a model (`hlsm subgoals eval`).
std::string subgoal_dataset_stamp(const std::filesystem::path& shared_dir,
                                  const std::string& split = "train");
// <cache>/datasets/subgoals/<stamp>.bin (<stamp>_limit<N>.bin for the first N trajectories).
std::filesystem::path subgoal_dataset_path(const std::filesystem::path& cache_dir,
                                           const std::string& stamp, std::size_t limit);

// One trajectory's examples, appended to `out`; false (nothing appended) when an action of
// the replay fails. `renderer` must have the asset's scene set.
bool collect_subgoal_examples(const SceneAsset& asset, const Trajectory& trajectory,
                              Renderer* renderer, std::vector<SubgoalExample>* out);

// Each trajectory's goals in `split` (its annotations' task_desc, the only text HLSM's high
// level reads), by split key: the rollouts' language.
std::map<std::string, std::vector<std::string>> split_goals(const AlfredData& data,
                                                            const std::string& split);

using DatasetProgress = std::function<void(std::size_t done, std::size_t total)>;

// The dataset of `split`'s first `limit` trajectories (0: all) in split-file order: train
// for training, valid_seen or valid_unseen for measuring; throws hlsm::Error for any other
// split (the test splits have no expert plans).
SubgoalDataset build_subgoal_dataset(const SceneLibrary& library, const AlfredData& data,
                                     const std::string& split, std::size_t limit,
                                     Renderer* renderer, const std::string& stamp,
                                     const DatasetProgress& progress = {});

// The file format: "HLSMSGDS", format version, stamp, counts, then the examples, one
// zlib-compressed chunk per trajectory (little-endian; docs/learning.md).
std::string encode_subgoal_dataset(const SubgoalDataset& dataset);
// Throws DataError(file, field, ...) for a malformed file or another stamp than
// `expected_stamp` (empty: any).
SubgoalDataset decode_subgoal_dataset(const std::string& bytes, const std::string& file,
                                      const std::string& expected_stamp);
void write_subgoal_dataset(const std::filesystem::path& path, const SubgoalDataset& dataset);
SubgoalDataset read_subgoal_dataset(const std::filesystem::path& path,
                                    const std::string& expected_stamp);

// A dataset file read one trajectory's examples at a time: train's examples take about
// 600 MB decoded, its file about 42 MB. Errors as decode_subgoal_dataset's.
class SubgoalDatasetStream {
 public:
  SubgoalDatasetStream(std::string bytes, const std::string& file,
                       const std::string& expected_stamp);
  static SubgoalDatasetStream open(const std::filesystem::path& path,
                                   const std::string& expected_stamp);
  ~SubgoalDatasetStream();
  SubgoalDatasetStream(SubgoalDatasetStream&&) noexcept;
  SubgoalDatasetStream(const SubgoalDatasetStream&) = delete;
  SubgoalDatasetStream& operator=(const SubgoalDatasetStream&) = delete;
  SubgoalDatasetStream& operator=(SubgoalDatasetStream&&) = delete;

  // The stamp and counts (no examples).
  const SubgoalDataset& header() const;
  // The next trajectory's examples into `out` (replacing what it held); false at the end,
  // after checking the counts and that nothing follows.
  bool next(std::vector<SubgoalExample>* out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct CachedSubgoalDataset {
  SubgoalDataset dataset;
  std::filesystem::path path;
  bool built = false;          // false: read from the cache
  double build_seconds = 0.0;  // replaying and writing (0 when read)
  std::string rebuild_reason;  // why a cached file was not read (empty: none was refused)
};

// The cached dataset for the data in `shared_dir`, built (and written) when absent,
// unreadable (another format, damaged) or `force`d; changed inputs give another stamp,
// hence another file.
CachedSubgoalDataset load_or_build_subgoal_dataset(const std::filesystem::path& shared_dir,
                                                   const std::filesystem::path& cache_dir,
                                                   std::size_t limit, bool force,
                                                   const DatasetProgress& progress = {},
                                                   const std::string& split = "train");

}  // namespace hlsm
