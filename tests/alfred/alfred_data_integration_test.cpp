// Integration tests on the real ALFRED data in the shared directory. They skip, saying so,
// when it is absent.

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "hlsm/alfred/dataset.h"
#include "hlsm/alfred/layout.h"
#include "hlsm/alfred/split_stats.h"
#include "hlsm/core/object_id.h"
#include "hlsm/core/rle_mask.h"

#include "test_support.h"

namespace hlsm {
namespace {

class AlfredDataIntegration : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto shared = testing::shared_data();
    if (!shared) {
      return;
    }
    data_ = new AlfredData(AlfredData::open(*shared / "alfred"));
    for (const Split& split : data_->split_file().splits) {
      (*splits_)[split.name] = data_->load_split(split.name);
    }
  }
  static void TearDownTestSuite() {
    delete data_;
    data_ = nullptr;
    splits_->clear();
  }
  void SetUp() override {
    if (data_ == nullptr) {
      GTEST_SKIP() << "shared data not found (set HLSM_SHARED): integration test skipped";
    }
  }

  static SplitStats stats(const std::string& split) {
    return compute_split_stats(data_->split_file().split(split), splits_->at(split));
  }

  static AlfredData* data_;
  static std::map<std::string, std::vector<Trajectory>>* splits_;
};

AlfredData* AlfredDataIntegration::data_ = nullptr;
std::map<std::string, std::vector<Trajectory>>* AlfredDataIntegration::splits_ =
    new std::map<std::string, std::vector<Trajectory>>();

TEST_F(AlfredDataIntegration, SplitCountsAreExactlyAlfreds) {
  const SplitStats train = stats("train");
  EXPECT_EQ(train.trajectories, 6574);
  EXPECT_EQ(train.episodes, 21023);
  EXPECT_EQ(train.floor_plans, 108);

  const SplitStats seen = stats("valid_seen");
  EXPECT_EQ(seen.trajectories, 251);
  EXPECT_EQ(seen.episodes, 820);
  EXPECT_EQ(seen.floor_plans, 88);
  EXPECT_EQ(seen.goal_conditions, 2109);
  EXPECT_EQ(seen.expert_steps, 41736);

  const SplitStats unseen = stats("valid_unseen");
  EXPECT_EQ(unseen.trajectories, 255);
  EXPECT_EQ(unseen.episodes, 821);
  EXPECT_EQ(unseen.floor_plans, 4);
  EXPECT_EQ(unseen.goal_conditions, 2120);
  EXPECT_EQ(unseen.expert_steps, 38370);

  const SplitStats tests_seen = stats("tests_seen");
  EXPECT_EQ(tests_seen.trajectories, 483);
  EXPECT_EQ(tests_seen.episodes, 1533);
  EXPECT_FALSE(tests_seen.goal_conditions.has_value());
  const SplitStats tests_unseen = stats("tests_unseen");
  EXPECT_EQ(tests_unseen.trajectories, 488);
  EXPECT_EQ(tests_unseen.episodes, 1529);
  EXPECT_FALSE(tests_unseen.expert_steps.has_value());
}

TEST_F(AlfredDataIntegration, TrajectoryCountsPerTaskTypeMatchTheReference) {
  // ALFRED 2.1.0's trajectories per task type, train / valid_seen / valid_unseen.
  const std::map<std::string, std::array<int, 3>> expected = {
      {"pick_two_obj_and_place", {1108, 33, 24}},
      {"pick_and_place_simple", {1034, 46, 30}},
      {"pick_and_place_with_movable_recep", {988, 34, 33}},
      {"pick_cool_then_place_in_recep", {920, 38, 36}},
      {"pick_heat_then_place_in_recep", {918, 34, 42}},
      {"pick_clean_then_place_in_recep", {895, 37, 36}},
      {"look_at_obj_in_light", {711, 29, 54}}};
  const std::array<std::string, 3> names = {"train", "valid_seen", "valid_unseen"};
  for (int s = 0; s < 3; ++s) {
    std::map<std::string, int> counts;
    for (const Trajectory& t : splits_->at(names[s])) {
      ++counts[std::string(task_type_name(*t.task_type))];
    }
    for (const auto& [type, per_split] : expected) {
      EXPECT_EQ(counts[type], per_split[s]) << names[s] << " " << type;
    }
  }
}

TEST_F(AlfredDataIntegration, EveryObjectIdRoundTrips) {
  int checked = 0;
  for (const auto& [name, trajectories] : *splits_) {
    for (const Trajectory& t : trajectories) {
      for (const LowAction& a : t.low_actions) {
        for (const std::string* id :
             {&a.api_action.object_id, &a.api_action.receptacle_object_id}) {
          if (!id->empty()) {
            ASSERT_EQ(format_object_id(parse_object_id(*id)), *id) << t.path;
            ++checked;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 50000);
}

// Distance of a coordinate from the nearest rounding boundary (x.xx5), in metres.
double distance_to_tie(double v) {
  const double scaled = std::fabs(v) * 100.0;
  return std::fabs(scaled - std::floor(scaled) - 0.5) / 100.0;
}

TEST_F(AlfredDataIntegration, PickupIdsAreFormattedFromObjectPoses) {
  // Every non-sliced PickupObject target is an object_poses entry of the same type, and
  // formatting that pose's position gives the id exactly, except where a coordinate lies
  // within 0.1 mm of a rounding tie: there the pose has drifted by a few micrometres from
  // the value the id was formatted from.
  int checked = 0;
  int near_ties = 0;
  for (const auto& [name, trajectories] : *splits_) {
    for (const Trajectory& t : trajectories) {
      for (const LowAction& a : t.low_actions) {
        if (a.api_action.action != "PickupObject") {
          continue;
        }
        const ObjectId id = parse_object_id(a.api_action.object_id);
        if (!id.part.empty()) {
          continue;
        }
        const ObjectPose* nearest = nullptr;
        double best = 1e9;
        for (const ObjectPose& p : t.scene.object_poses) {
          if (p.object_type() != id.type) {
            continue;
          }
          const double d = std::max({std::fabs(p.position.x - id.x), std::fabs(p.position.y - id.y),
                                     std::fabs(p.position.z - id.z)});
          if (d < best) {
            best = d;
            nearest = &p;
          }
        }
        ASSERT_NE(nearest, nullptr) << t.path << " " << a.api_action.object_id;
        ++checked;
        const auto& pos = nearest->position;
        const std::string formatted = format_object_id(id.type, pos.x, pos.y, pos.z);
        if (formatted == a.api_action.object_id) {
          EXPECT_LE(best, 0.005 + 1e-9) << t.path << " " << a.api_action.object_id;
          continue;
        }
        ++near_ties;
        const double tie =
            std::min({distance_to_tie(pos.x), distance_to_tie(pos.y), distance_to_tie(pos.z)});
        EXPECT_LT(tie, 1e-4) << t.path << ": " << a.api_action.object_id << " formatted as "
                             << formatted;
      }
    }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_LT(near_ties, checked / 100) << near_ties << " of " << checked;
}

TEST_F(AlfredDataIntegration, RecordedMasksDecodeToTheirBboxes) {
  int masks = 0;
  for (const Trajectory& t : splits_->at("valid_seen")) {
    for (std::size_t i = 0; i < t.low_actions.size(); ++i) {
      const auto& interaction = t.low_actions[i].interaction;
      if (!interaction || !interaction->has_mask) {
        continue;
      }
      const BinaryMask mask = decode_rle(interaction->mask);
      ASSERT_GT(mask.count(), 0) << t.path << " action " << i;
      EXPECT_EQ(alfred_bbox(mask), interaction->bbox) << t.path << " action " << i;
      ++masks;
    }
  }
  EXPECT_EQ(masks, 1636);  // the shared copy keeps masks in valid_seen only
}

TEST_F(AlfredDataIntegration, AllLayoutsLoad) {
  const auto plans = list_floor_plans(data_->layouts_directory());
  ASSERT_EQ(plans.size(), 120u);
  std::size_t cells = 0;
  for (const std::string& plan : plans) {
    const Layout layout = load_layout(data_->layouts_directory(), plan);
    EXPECT_FALSE(layout.reachable.empty()) << plan;
    cells += layout.reachable.size();
  }
  EXPECT_GT(cells, 10000u);
}

}  // namespace
}  // namespace hlsm
