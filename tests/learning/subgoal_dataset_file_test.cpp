// The subgoal dataset's file: a round trip keeps every example exactly, a sparse map
// restores the voxel map it was captured from, and bad or stale headers are refused with
// errors naming the file and the field.

#include <gtest/gtest.h>

#include "hlsm/core/error.h"
#include "hlsm/learning/subgoal_dataset.h"

#include "test_support.h"

namespace hlsm {
namespace {

// A map with a few voxels of data (one holding two classes, one only occupied) and a
// block of observed voxels.
VoxelMap sample_map() {
  VoxelMap map;
  std::vector<float> values(kNumClasses, 0.0f);
  values[3] = 1.0f;
  map.set_voxel(VoxelMap::index(30, 30, 1), values.data(), 1.0f, true);
  values[7] = 0.25f;
  map.set_voxel(VoxelMap::index(31, 30, 2), values.data(), 0.0f, true);
  map.set_voxel(VoxelMap::index(10, 5, 0), nullptr, 1.0f, false);
  for (int z = 0; z < kMapZ; ++z) {
    map.set_voxel(VoxelMap::index(20, 20, z), nullptr, 0.0f, true);
  }
  return map;
}

SubgoalDataset sample_dataset() {
  SubgoalDataset d;
  d.stamp = "abc-subgoals1";
  d.limit = 2;
  d.trajectories = 2;
  d.skipped = 1;
  const SparseVoxelMap map = SparseVoxelMap::capture(sample_map());
  for (int i = 0; i < 3; ++i) {
    SubgoalExample e;
    e.trajectory = i < 2 ? "pick_x/trial_1" : "pick_y/trial_2";
    e.subgoal_index = i;
    e.low_action = 10 + i;
    e.map = map;
    e.inventory_class = i == 1 ? 5 : -1;
    for (int k = 0; k < i; ++k) {
      e.history_types.push_back(SubgoalType::kPickup);
      e.history_classes.push_back(5);
    }
    e.type = i == 2 ? SubgoalType::kStop : SubgoalType::kPut;
    e.argument_class = i == 2 ? -1 : 9;
    if (i < 2) {
      e.argument_voxels = {12, 400, 37209};
    }
    d.examples.push_back(e);
  }
  return d;
}

TEST(SparseVoxelMap, RestoresTheCapturedMap) {
  const VoxelMap map = sample_map();
  const SparseVoxelMap sparse = SparseVoxelMap::capture(map);
  EXPECT_EQ(sparse.voxels.size(), 3u);
  EXPECT_EQ(sparse.values.size(), 3u);
  VoxelMap restored;
  sparse.restore(&restored);
  for (int x = 0; x < kMapX; ++x) {
    for (int y = 0; y < kMapY; ++y) {
      for (int z = 0; z < kMapZ; ++z) {
        ASSERT_EQ(restored.observed(x, y, z), map.observed(x, y, z));
        ASSERT_EQ(restored.occupancy(x, y, z), map.occupancy(x, y, z));
        for (int c = 0; c < kNumClasses; ++c) {
          ASSERT_EQ(restored.value(x, y, z, c), map.value(x, y, z, c));
        }
      }
    }
  }
  EXPECT_EQ(restored.affordances(), map.affordances());
  EXPECT_EQ(sparse.class_max()[7], 0.25f);
}

TEST(SubgoalDatasetFile, RoundTripKeepsEveryExample) {
  const SubgoalDataset d = sample_dataset();
  const testing::TempDir dir;
  const auto path = subgoal_dataset_path(dir.path(), d.stamp, d.limit);
  EXPECT_EQ(path.filename(), "abc-subgoals1_limit2.bin");
  write_subgoal_dataset(path, d);
  const SubgoalDataset back = read_subgoal_dataset(path, d.stamp);
  EXPECT_EQ(back.stamp, d.stamp);
  EXPECT_EQ(back.limit, 2u);
  EXPECT_EQ(back.trajectories, 2u);
  EXPECT_EQ(back.skipped, 1u);
  ASSERT_EQ(back.examples.size(), d.examples.size());
  for (std::size_t i = 0; i < d.examples.size(); ++i) {
    EXPECT_TRUE(back.examples[i] == d.examples[i]) << i;
  }
  EXPECT_EQ(encode_subgoal_dataset(back), encode_subgoal_dataset(d));
}

TEST(SubgoalDatasetFile, StreamsOneTrajectoryAtATime) {
  const SubgoalDataset d = sample_dataset();
  SubgoalDatasetStream stream(encode_subgoal_dataset(d), "sg.bin", d.stamp);
  EXPECT_EQ(stream.header().trajectories, 2u);
  EXPECT_TRUE(stream.header().examples.empty());
  std::vector<SubgoalExample> chunk;
  ASSERT_TRUE(stream.next(&chunk));
  ASSERT_EQ(chunk.size(), 2u);
  EXPECT_TRUE(chunk[1] == d.examples[1]);
  ASSERT_TRUE(stream.next(&chunk));
  ASSERT_EQ(chunk.size(), 1u);
  EXPECT_TRUE(chunk[0] == d.examples[2]);
  EXPECT_FALSE(stream.next(&chunk));
  EXPECT_TRUE(chunk.empty());
}

// The DataError decoding `bytes` throws (fails the test if none).
DataError decode_error(const std::string& bytes, const std::string& stamp = "") {
  try {
    decode_subgoal_dataset(bytes, "sg.bin", stamp);
  } catch (const DataError& e) {
    return e;
  }
  ADD_FAILURE() << "no DataError";
  return DataError("", "", "");
}

TEST(SubgoalDatasetFile, RefusesBadHeaders) {
  const std::string good = encode_subgoal_dataset(sample_dataset());
  std::string bad = good;
  bad[0] = 'X';
  EXPECT_EQ(decode_error(bad).field(), "magic");
  EXPECT_EQ(decode_error(bad).file(), "sg.bin");
  bad = good;
  bad[8] = 99;  // the format version's low byte
  const DataError version = decode_error(bad);
  EXPECT_EQ(version.field(), "format_version");
  EXPECT_NE(std::string(version.what()).find("format 99"), std::string::npos) << version.what();
  EXPECT_EQ(decode_error(good.substr(0, 5)).field(), "magic");
  EXPECT_EQ(decode_error(good.substr(0, 20)).field(), "stamp");
  const DataError truncated = decode_error(good.substr(0, good.size() - 3));
  EXPECT_NE(truncated.problem().find("truncated"), std::string::npos) << truncated.what();
  EXPECT_EQ(decode_error(good + "x").field(), "chunks");
}

TEST(SubgoalDatasetFile, RefusesAStaleStamp) {
  const std::string good = encode_subgoal_dataset(sample_dataset());
  const DataError e = decode_error(good, "def-subgoals1");
  EXPECT_EQ(e.field(), "stamp");
  EXPECT_NE(e.problem().find("stale"), std::string::npos) << e.what();
  EXPECT_NO_THROW(decode_subgoal_dataset(good, "sg.bin", "abc-subgoals1"));
}

TEST(SubgoalDatasetFile, MissingFileNamesIt) {
  const testing::TempDir dir;
  try {
    read_subgoal_dataset(dir.path() / "none.bin", "x");
    FAIL() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(e.file().find("none.bin"), std::string::npos);
  }
}

}  // namespace
}  // namespace hlsm
