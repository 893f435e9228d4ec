// Oracle perception: the percept straight from the ground truth, and the perception modes.

#include "hlsm/perception/oracle_perception.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hlsm/core/error.h"
#include "hlsm/core/ontology.h"

namespace hlsm {
namespace {

constexpr int kW = 300;
constexpr int kH = 300;

// An observation with ground-truth depth (varying) and segmentation (a few classes).
Observation ground_truth_observation() {
  Observation o;
  o.rgb.width = kW;
  o.rgb.height = kH;
  o.rgb.channels = 3;
  o.rgb.data.assign(kW * kH * 3, 128);
  std::vector<float> depth(kW * kH);
  std::vector<std::int16_t> seg(kW * kH);
  const std::int16_t classes[3] = {static_cast<std::int16_t>(class_index("Floor")),
                                   static_cast<std::int16_t>(class_index("Apple")),
                                   static_cast<std::int16_t>(kUnknownClass)};
  for (int i = 0; i < kW * kH; ++i) {
    depth[i] = 0.5f + 0.001f * static_cast<float>(i % 4000);
    seg[i] = classes[(i / 7) % 3];
  }
  o.depth = depth;
  o.segmentation = seg;
  return o;
}

TEST(OraclePerception, OneTrustedClassPerPixelFromTheGroundTruth) {
  OraclePerception perception;
  EXPECT_TRUE(perception.needs_ground_truth_depth());
  EXPECT_TRUE(perception.needs_ground_truth_segmentation());
  const Observation o = ground_truth_observation();
  const Percept p = perception.perceive(o, -1);
  EXPECT_EQ(p.width, kW);
  EXPECT_EQ(p.height, kH);
  EXPECT_EQ(p.depth, *o.depth);
  ASSERT_EQ(p.trusted.size(), static_cast<std::size_t>(kW * kH));
  EXPECT_EQ(p.trusted, std::vector<std::uint8_t>(kW * kH, 1));
  ASSERT_EQ(p.offsets.size(), static_cast<std::size_t>(kW * kH + 1));
  ASSERT_EQ(p.classes.size(), static_cast<std::size_t>(kW * kH));
  ASSERT_EQ(p.probabilities.size(), static_cast<std::size_t>(kW * kH));
  for (int i = 0; i < kW * kH; ++i) {
    ASSERT_EQ(p.offsets[i], i) << i;
    ASSERT_EQ(p.classes[i], (*o.segmentation)[i]) << i;
    ASSERT_EQ(p.probabilities[i], 1.0f) << i;
  }
  EXPECT_EQ(p.offsets[kW * kH], kW * kH);
  EXPECT_EQ(p.classes[7], class_index("Apple"));
  EXPECT_EQ(p.classes[14], kUnknownClass);

  // The argument class changes nothing: ground truth has no depth slack to give.
  const Percept q = perception.perceive(o, class_index("Apple"));
  EXPECT_EQ(q.depth, p.depth);
  EXPECT_EQ(q.trusted, p.trusted);
  EXPECT_EQ(q.offsets, p.offsets);
  EXPECT_EQ(q.classes, p.classes);
  EXPECT_EQ(q.probabilities, p.probabilities);
}

TEST(OraclePerception, ThePerceptBuildsTheMapAsTheGroundTruthSays) {
  // Every pixel Apple at 2 m from a level camera at the start: voxel column x = 38 (see
  // voxel_map_test.cpp), through the oracle's percept.
  Observation o;
  o.rgb.width = kW;
  o.rgb.height = kH;
  o.rgb.channels = 3;
  o.rgb.data.assign(kW * kH * 3, 0);
  o.depth = std::vector<float>(kW * kH, 2.0f);
  o.segmentation = std::vector<std::int16_t>(kW * kH, class_index("Apple"));
  OraclePerception perception;
  VoxelMap map;
  CameraPose camera;
  camera.pitch = 0.0;
  map.update(perception.perceive(o, -1), camera);
  EXPECT_FLOAT_EQ(map.value(38, 30, 5, class_index("Apple")), 1.0f);
  EXPECT_EQ(map.value(38, 30, 5, class_index("Floor")), 0.0f);
  EXPECT_EQ(map.value(37, 30, 5, class_index("Apple")), 0.0f);
}

TEST(OraclePerception, ThrowsWithoutTheGroundTruth) {
  OraclePerception perception;
  Observation no_depth = ground_truth_observation();
  no_depth.depth.reset();
  EXPECT_THROW(perception.perceive(no_depth, -1), Error);
  Observation no_segmentation = ground_truth_observation();
  no_segmentation.segmentation.reset();
  EXPECT_THROW(perception.perceive(no_segmentation, -1), Error);
  try {
    perception.perceive(Observation(), -1);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ground-truth"), std::string::npos) << e.what();
  }
}

TEST(MakePerception, OracleIsTheOnlyModeAvailable) {
  const std::unique_ptr<Perception> oracle = make_perception("oracle");
  ASSERT_NE(oracle, nullptr);
  EXPECT_NE(dynamic_cast<OraclePerception*>(oracle.get()), nullptr);
  EXPECT_TRUE(oracle->needs_ground_truth_depth());
  EXPECT_TRUE(oracle->needs_ground_truth_segmentation());
}

// The message of the hlsm::Error `mode` throws, or "" if it does not throw one.
std::string error_of(const std::string& mode) {
  try {
    make_perception(mode);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(MakePerception, LearnedModesThrowNamingTheMode) {
  for (const std::string mode : {"learned", "oracle-depth", "oracle-segmentation"}) {
    EXPECT_THROW(make_perception(mode), Error) << mode;
    const std::string message = error_of(mode);
    EXPECT_NE(message.find("'" + mode + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("not trained"), std::string::npos) << message;
  }
}

TEST(MakePerception, AnUnknownModeThrowsNamingIt) {
  for (const std::string mode : {"magic", "", "Oracle"}) {
    EXPECT_THROW(make_perception(mode), Error) << mode;
    const std::string message = error_of(mode);
    EXPECT_NE(message.find("unknown perception mode '" + mode + "'"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace hlsm
