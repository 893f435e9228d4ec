// The language encoder's training step on a CPU: forward + backward of the CPU-sized BERT
// (BertConfig::cpu_small) on a batch of 32 goals of 50 tokens, with and without the MLM
// head, on 1 and 2 threads. Run: build/bin/hlsm_bench_nn.

#include <benchmark/benchmark.h>

#include "hlsm/nn/bert_encoder.h"

namespace {

constexpr std::int64_t kBatch = 32;
constexpr std::int64_t kTokens = 50;

// range(0): threads; range(1): 1 to add the MLM head's logits over the 2,000 pieces.
void BM_BertSmallForwardBackward(benchmark::State& state) {
  torch::set_num_threads(static_cast<int>(state.range(0)));
  torch::manual_seed(0);
  const auto config = hlsm::BertConfig::cpu_small();
  hlsm::BertEncoder encoder(config);
  hlsm::BertMlmHead head(encoder);
  const bool mlm = state.range(1) != 0;
  const auto ids = torch::randint(5, config.vocab_size, {kBatch, kTokens}, torch::kLong);
  // Goals of 10..50 tokens, padded.
  const auto lengths = torch::randint(10, kTokens + 1, {kBatch, 1}, torch::kLong);
  const auto mask = torch::arange(kTokens).unsqueeze(0).lt(lengths);
  const auto labels = torch::where(mask, ids, torch::full_like(ids, hlsm::kIgnoreLabel));
  for (auto _ : state) {
    encoder->zero_grad();
    head->zero_grad();
    const auto out = encoder(ids, mask);
    const auto loss =
        mlm ? hlsm::masked_lm_loss(head(out.hidden), labels) : out.cls.square().mean();
    loss.backward();
    benchmark::DoNotOptimize(loss.item<float>());
  }
  state.SetItemsProcessed(state.iterations() * kBatch);
}
BENCHMARK(BM_BertSmallForwardBackward)
    ->ArgNames({"threads", "mlm"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
