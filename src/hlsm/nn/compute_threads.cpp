#include "hlsm/nn/compute_threads.h"

#include <dlfcn.h>
#include <torch/torch.h>

namespace hlsm {

void set_compute_threads(int threads) {
  if (threads > 0) {
    torch::set_num_threads(threads);
  }
  // OpenBLAS, when it is the BLAS LibTorch was linked with (found at run time: another
  // BLAS has no such function, and then there is nothing to do).
  using SetThreads = void (*)(int);
  if (auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) {
    set(1);
  }
}

}  // namespace hlsm
