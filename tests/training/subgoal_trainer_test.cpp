// SubgoalTrainer: a tiny model learns which argument each goal names (the loss falls below
// a stated value and the teacher-forced accuracy reaches 1), a resumed run continues
// exactly, a checkpoint of another vocabulary is refused naming the tensor, and the saved
// directory loads back with the same weights.

#include "hlsm/training/subgoal_trainer.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hlsm/core/error.h"
#include "hlsm/core/ontology.h"
#include "hlsm/language/wordpiece_trainer.h"
#include "hlsm/training/subgoal_evaluation.h"

#include "nn/bert_fixtures.h"
#include "test_support.h"

namespace hlsm {
namespace {

std::vector<std::string> goals_text() {
  return {"put a washed apple in the fridge", "put a washed mug in the fridge",
          "put a washed egg in the fridge"};
}

Vocabulary tiny_vocabulary(int size = 60) {
  WordPieceTrainerOptions options;
  options.vocab_size = size;
  return train_wordpiece(goals_text(), options).vocabulary;
}

// The nn tests' tiny encoder over `vocabulary`, one layer, without dropout.
BertConfig tiny_bert(const Vocabulary& vocabulary) {
  BertConfig config = testing::tiny_bert_config();
  config.vocab_size = vocabulary.size();
  config.num_hidden_layers = 1;
  config.hidden_dropout = 0.0;
  return config;
}

SubgoalModelConfig tiny_model() {
  return testing::tiny_subgoal_config();
}

constexpr const char* kObjects[] = {"Apple", "Mug", "Egg"};

// A map observed everywhere with each object in one voxel, object i at (10 + 5i, 20).
SparseVoxelMap map_of_objects() {
  VoxelMap map;
  for (int i = 0; i < kNumVoxels; ++i) {
    map.set_voxel(i, nullptr, 0.0f, true);
  }
  for (int i = 0; i < 3; ++i) {
    std::vector<float> values(kNumClasses, 0.0f);
    values[class_index(kObjects[i])] = 1.0f;
    map.set_voxel(VoxelMap::index(10 + 5 * i, 20, 3), values.data(), 1.0f, true);
  }
  return SparseVoxelMap::capture(map);
}

// Three episodes of one plan (Pickup X, Put Fridge, Stop) in one map holding every X: X is
// named only by the goal.
std::vector<SubgoalRollout> rollouts() {
  const int fridge = class_index("Fridge");
  const SparseVoxelMap map = map_of_objects();
  std::vector<SubgoalRollout> out;
  for (int i = 0; i < 3; ++i) {
    const int object = class_index(kObjects[i]);
    SubgoalRollout r;
    r.goals = {goals_text()[i]};
    const std::string key = "train/t" + std::to_string(i);
    auto add = [&](SubgoalType type, int cls, std::vector<std::uint16_t> voxels) {
      SubgoalExample e;
      e.trajectory = key;
      e.subgoal_index = static_cast<int>(r.examples.size());
      e.map = map;
      for (const SubgoalExample& before : r.examples) {
        e.history_types.push_back(before.type);
        e.history_classes.push_back(before.argument_class);
      }
      e.type = type;
      e.argument_class = cls;
      e.argument_voxels = std::move(voxels);
      r.examples.push_back(e);
    };
    add(SubgoalType::kPickup, object,
        {static_cast<std::uint16_t>(VoxelMap::index(10 + 5 * i, 20, 3))});
    add(SubgoalType::kPut, fridge, {});
    add(SubgoalType::kStop, -1, {});
    out.push_back(std::move(r));
  }
  return out;
}

SubgoalModelBundle tiny_bundle(const Vocabulary& vocabulary) {
  torch::manual_seed(3);
  const BertConfig bert = tiny_bert(vocabulary);
  return SubgoalModelBundle::create(bert, vocabulary, BertEncoder(bert), tiny_model());
}

SubgoalTrainerOptions fast_options() {
  SubgoalTrainerOptions options;
  options.learning_rate = 3e-3;
  options.language_learning_rate = 1e-2;
  options.language_warmup_steps = 0;
  options.seed = 5;
  return options;
}

class SubgoalTrainerTest : public ::testing::Test {
 protected:
  void SetUp() override { torch::set_num_threads(1); }
};

TEST_F(SubgoalTrainerTest, RolloutsGroupATrajectorysExamples) {
  std::vector<SubgoalExample> examples;
  for (const SubgoalRollout& r : rollouts()) {
    examples.insert(examples.end(), r.examples.begin(), r.examples.end());
  }
  const auto grouped = make_subgoal_rollouts(
      examples, {{"train/t0", {"a"}}, {"train/t1", {"b"}}, {"train/t2", {"c"}}});
  ASSERT_EQ(grouped.size(), 3u);
  EXPECT_EQ(grouped[1].examples.size(), 3u);
  EXPECT_EQ(grouped[1].goals, std::vector<std::string>{"b"});
  EXPECT_THROW(make_subgoal_rollouts(examples, {{"train/t0", {"a"}}}), Error);
}

// The summed loss starts near ln 9 + ln 125 (+ the mask's) and falls below 0.5 once the
// type, the goal's argument and the one-cell mask are fitted.
TEST_F(SubgoalTrainerTest, TinyModelLearnsTheArgumentFromTheGoal) {
  const Vocabulary vocabulary = tiny_vocabulary();
  SubgoalTrainer trainer(tiny_bundle(vocabulary), rollouts(), fast_options());
  double first = 0.0, last = 0.0;
  for (int step = 0; step < 150; ++step) {
    const double loss = trainer.step().loss;
    first = step < 3 ? first + loss / 3.0 : first;
    last = loss;
  }
  EXPECT_GT(first, 5.0);
  EXPECT_LT(last, 0.5) << "first " << first;
  const SubgoalMetrics m = evaluate_subgoal_model(trainer.bundle(), rollouts());
  EXPECT_EQ(m.episodes, 3u);
  EXPECT_EQ(m.subgoals, 9u);
  EXPECT_DOUBLE_EQ(m.joint_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(m.plan_exact_match, 1.0);
  EXPECT_GT(m.mask_target_mass, 0.5);
  // Without the goal the argument cannot be told: at most one of the three is right.
  SubgoalAblation no_language;
  no_language.language = true;
  EXPECT_LT(evaluate_subgoal_model(trainer.bundle(), rollouts(), no_language).plan_exact_match,
            0.5);
}

TEST_F(SubgoalTrainerTest, ResumedRunContinuesExactly) {
  const Vocabulary vocabulary = tiny_vocabulary();
  const testing::TempDir dir;
  const auto path = dir.path() / "checkpoint.safetensors";
  SubgoalTrainer straight(tiny_bundle(vocabulary), rollouts(), fast_options());
  for (int i = 0; i < 6; ++i) {
    straight.step();
  }
  SubgoalTrainer first(tiny_bundle(vocabulary), rollouts(), fast_options());
  for (int i = 0; i < 3; ++i) {
    first.step();
  }
  first.save_checkpoint(path);
  SubgoalTrainer resumed(tiny_bundle(vocabulary), rollouts(), fast_options());
  resumed.load_checkpoint(path);
  EXPECT_EQ(resumed.steps_done(), 3);
  for (int i = 0; i < 3; ++i) {
    resumed.step();
  }
  const NamedTensors a = straight.bundle().parameters();
  const NamedTensors b = resumed.bundle().parameters();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LE((a[i].second - b[i].second).abs().max().item<double>(), 1e-6) << a[i].first;
  }
}

TEST_F(SubgoalTrainerTest, RefusesACheckpointOfAnotherVocabulary) {
  const testing::TempDir dir;
  const auto path = dir.path() / "checkpoint.safetensors";
  SubgoalTrainer(tiny_bundle(tiny_vocabulary(40)), rollouts(), fast_options())
      .save_checkpoint(path);
  SubgoalTrainer other(tiny_bundle(tiny_vocabulary(60)), rollouts(), fast_options());
  try {
    other.load_checkpoint(path);
    FAIL() << "a checkpoint of another vocabulary was accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("bert.embeddings.word_embeddings.weight"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(other.steps_done(), 0);
}

TEST_F(SubgoalTrainerTest, SavedModelLoadsWithTheSameWeights) {
  const Vocabulary vocabulary = tiny_vocabulary();
  const testing::TempDir dir;
  SubgoalTrainer trainer(tiny_bundle(vocabulary), rollouts(), fast_options());
  trainer.step();
  save_subgoal_model(dir.path(), trainer.bundle());
  const SubgoalModelBundle loaded = load_subgoal_model(dir.path());
  const NamedTensors a = trainer.bundle().parameters();
  const NamedTensors b = loaded.parameters();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].first, b[i].first);
    EXPECT_TRUE(a[i].second.equal(b[i].second)) << a[i].first;
  }
  EXPECT_EQ(loaded.config.width, 32);
  EXPECT_EQ(loaded.vocabulary.size(), vocabulary.size());
}

TEST_F(SubgoalTrainerTest, ModelDirectoryErrorsNameTheFileAndTensor) {
  const Vocabulary vocabulary = tiny_vocabulary();
  const testing::TempDir dir;
  EXPECT_THROW(load_subgoal_model(dir.path()), DataError);  // nothing there
  save_subgoal_model(dir.path(), tiny_bundle(vocabulary));
  // Another vocabulary beside the weights: refused by size.
  tiny_vocabulary(40).save(dir.path() / "vocab.txt");
  try {
    load_subgoal_model(dir.path());
    FAIL() << "a vocabulary of another size was accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("vocab.txt"), std::string::npos) << e.what();
  }
  // A model of another width under the same names: refused naming a tensor.
  vocabulary.save(dir.path() / "vocab.txt");
  SubgoalModelConfig wide = tiny_model();
  wide.width = 64;
  const BertConfig bert = tiny_bert(vocabulary);
  SubgoalModelBundle other = SubgoalModelBundle::create(bert, vocabulary, BertEncoder(bert), wide);
  std::map<std::string, std::string> metadata = other.metadata();
  metadata["width"] = "32";
  save_parameters(dir.path() / "model.safetensors", other.parameters(), metadata);
  try {
    load_subgoal_model(dir.path());
    FAIL() << "a model of another shape was accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("subgoal."), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hlsm
