#include "hlsm/sim/replay/replay_text.h"

#include <gtest/gtest.h>

namespace hlsm {
namespace {

ReplayEpisode episode(const std::string& key, RoomType room, int met, int total) {
  ReplayEpisode e;
  e.trajectory = key;
  e.room_type = room;
  e.goal.met = met;
  e.goal.total = total;
  return e;
}

ReplayEpisode::MaskRecord record(int step, const std::string& target, const std::string& chosen) {
  ReplayEpisode::MaskRecord m;
  m.step = step;
  m.action = "PickupObject";
  m.target_id = target;
  m.chosen_id = chosen;
  m.iou = 0.25;
  return m;
}

TEST(ReplayText, ListsEachFailedEpisodeByItsFirstMaskDisagreement) {
  ReplayEpisode ok = episode("a/trial_1", RoomType::kBathroom, 2, 2);
  ok.mask_interactions = 2;
  ok.mask_agreements = 2;
  ReplayEpisode failed = episode("b/trial_2", RoomType::kKitchen, 1, 3);
  failed.mask_records = {record(3, "Apple|1", "Apple|1"), record(7, "Knife|2", "Spoon|3"),
                         record(9, "Mug|4", "")};
  failed.mask_interactions = 3;
  failed.mask_agreements = 1;
  failed.failures.push_back({9, "PutObject", "Fridge|5", FailureReason::kNotVisible, "hidden"});
  const std::string text = replay_report_text(InteractMode::kMask, {ok, failed});
  EXPECT_NE(text.find("bathroom         1  1.0000  1.0000"), std::string::npos) << text;
  EXPECT_NE(text.find("kitchen          1  0.0000  0.3333"), std::string::npos) << text;
  EXPECT_NE(text.find("1 failed episode, by"), std::string::npos) << text;
  EXPECT_NE(text.find("b/trial_2: step 7 PickupObject Knife|2: the mask selects Spoon|3 (the "
                      "recorded object's mask IoU 0.25); then step 9 PutObject Fridge|5 failed: "
                      "hidden\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("a/trial_1"), std::string::npos) << text;
}

TEST(ReplayText, ByMaskAFailureAtTheDisagreementIsNotNamedTwice) {
  ReplayEpisode failed = episode("c/trial_3", RoomType::kKitchen, 0, 1);
  failed.mask_records = {record(4, "Knife|2", "CounterTop|6")};
  failed.failures.push_back(
      {4, "PickupObject", "CounterTop|6", FailureReason::kNotPickupable, "can't be picked up"});
  const std::string text = replay_report_text(InteractMode::kMask, {failed});
  EXPECT_NE(text.find("the mask selects CounterTop|6 (the recorded object's mask IoU 0.25)\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("then"), std::string::npos) << text;
}

TEST(ReplayText, ByObjectIdListsTheFirstFailedActionAndCapsTheList) {
  std::vector<ReplayEpisode> episodes;
  for (int i = 0; i < 4; ++i) {
    ReplayEpisode e = episode("t" + std::to_string(i), RoomType::kBedroom, 0, 1);
    e.failures.push_back({i, "OpenObject", "Drawer|1", FailureReason::kNotVisible, "too far"});
    episodes.push_back(e);
  }
  episodes[0].failures.clear();
  const std::string text = replay_report_text(InteractMode::kObjectId, episodes, 3);
  EXPECT_NE(text.find("4 failed episodes"), std::string::npos) << text;
  EXPECT_NE(text.find("t0: goal conditions 0 of 1, no action failed"), std::string::npos) << text;
  EXPECT_NE(text.find("t1: step 1 OpenObject Drawer|1 failed: too far"), std::string::npos) << text;
  EXPECT_EQ(text.find("t3:"), std::string::npos) << text;
  EXPECT_NE(text.find("and 1 more"), std::string::npos) << text;
  EXPECT_EQ(text.find("mask"), std::string::npos) << text;
}

TEST(ReplayText, SaysWhenNoEpisodeFailed) {
  const std::string text =
      replay_report_text(InteractMode::kObjectId, {episode("x", RoomType::kLivingRoom, 1, 1)});
  EXPECT_NE(text.find("living_room      1  1.0000"), std::string::npos) << text;
  EXPECT_NE(text.find("no episode failed"), std::string::npos) << text;
}

}  // namespace
}  // namespace hlsm
