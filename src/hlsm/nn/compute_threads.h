#pragma once
// How many cores LibTorch computes on. Its intra-op threads (OpenMP) and OpenBLAS's own
// thread pool otherwise both spin on the same cores: on 2 cores that made a subgoal
// training step 2.6 times slower. OpenBLAS is kept to one thread inside each op.

namespace hlsm {

// LibTorch's intra-op threads = `threads` (when positive), OpenBLAS's = 1.
void set_compute_threads(int threads);

}  // namespace hlsm
