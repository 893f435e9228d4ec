// The learned high level on a tiny untrained model: the same seed gives the same subgoal,
// a sampled argument's mask lies on that class's voxels of the map and peaks at 1, and a
// class the map does not hold gives no mask (the low level explores).

#include "hlsm/highlevel/learned_high_level.h"

#include <algorithm>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hlsm/core/ontology.h"
#include "hlsm/language/vocabulary.h"

#include "nn/bert_fixtures.h"

namespace hlsm {
namespace {

SubgoalModelBundle tiny_bundle() {
  torch::manual_seed(1);
  std::vector<std::string> tokens = {"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]",
                                     "put",   "the",   "apple", "in",    "fridge"};
  Vocabulary vocabulary = Vocabulary::from_tokens(tokens);
  BertConfig bert = testing::tiny_bert_config();
  bert.vocab_size = vocabulary.size();
  SubgoalModelBundle bundle = SubgoalModelBundle::create(
      bert, std::move(vocabulary), BertEncoder(bert), testing::tiny_subgoal_config());
  bundle.eval();
  return bundle;
}

class LearnedHighLevelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    torch::set_num_threads(1);
    std::vector<float> apple(kNumClasses, 0.0f);
    apple[class_index("Apple")] = 1.0f;
    for (int x = 20; x < 23; ++x) {
      map_.set_voxel(VoxelMap::index(x, 30, 4), apple.data(), 1.0f, true);
    }
  }

  SubgoalModelBundle bundle_ = tiny_bundle();
  VoxelMap map_;
  Inventory inventory_;
  SubgoalHistory history_;
};

TEST_F(LearnedHighLevelTest, TheSameSeedGivesTheSameSubgoal) {
  const HighLevelInput input{&map_, &inventory_, &history_};
  LearnedHighLevel a(&bundle_, "put the apple in the fridge");
  LearnedHighLevel b(&bundle_, "put the apple in the fridge");
  Rng ra(11), rb(11);
  for (int i = 0; i < 5; ++i) {
    const Subgoal sa = a.next(input, ra);
    const Subgoal sb = b.next(input, rb);
    EXPECT_EQ(sa.type, sb.type);
    EXPECT_EQ(sa.argument_class, sb.argument_class);
    EXPECT_EQ(sa.argument_mask, sb.argument_mask);
  }
}

TEST_F(LearnedHighLevelTest, TheMaskLiesOnTheArgumentsVoxels) {
  LearnedHighLevel high(&bundle_, "put the apple in the fridge");
  Subgoal apple;
  apple.type = SubgoalType::kPickup;
  apple.argument_class = class_index("Apple");
  const std::vector<float> mask = high.argument_mask(apple, map_);
  ASSERT_EQ(mask.size(), static_cast<std::size_t>(kNumVoxels));
  EXPECT_FLOAT_EQ(*std::max_element(mask.begin(), mask.end()), 1.0f);
  for (int v = 0; v < kNumVoxels; ++v) {
    if (mask[v] > 0.0f) {
      EXPECT_GT(map_.value(v / (kMapY * kMapZ), v / kMapZ % kMapY, v % kMapZ, class_index("Apple")),
                0.0f)
          << v;
    }
  }
  Subgoal fridge = apple;
  fridge.argument_class = class_index("Fridge");
  EXPECT_TRUE(high.argument_mask(fridge, map_).empty());
}

}  // namespace
}  // namespace hlsm
