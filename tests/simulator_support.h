#pragma once
// The simulator for integration tests: the suite's compiled scenes (the hlsm_scenes
// fixture's, or a temporary build by hand) and a renderer, opened once per test program.
// Tests skip, saying why, without the shared data or an EGL/OpenGL context.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "hlsm/core/error.h"
#include "hlsm/sim/assets/scene_library.h"
#include "hlsm/sim/render/renderer.h"

#include "test_support.h"

namespace hlsm::testing {

struct TestSimulator {
  std::optional<std::filesystem::path> shared;
  std::unique_ptr<Renderer> renderer;
  std::string no_renderer;  // why there is no renderer
  std::unique_ptr<SceneCache> cache;
  std::unique_ptr<SceneLibrary> library;

  static std::unique_ptr<TestSimulator> open() {
    auto sim = std::make_unique<TestSimulator>();
    sim->shared = shared_data();
    if (!sim->shared) {
      return sim;
    }
    try {
      sim->renderer = Renderer::create();
    } catch (const Error& e) {
      sim->no_renderer = e.what();
      return sim;
    }
    sim->cache = std::make_unique<SceneCache>();
    sim->library =
        std::make_unique<SceneLibrary>(SceneLibrary::open(*sim->shared, sim->cache->path()));
    return sim;
  }

  // Why a test must skip; empty when the simulator is there.
  std::string skip_reason() const {
    if (!no_renderer.empty()) {
      return "no EGL/OpenGL here: " + no_renderer;
    }
    if (library == nullptr) {
      return "shared data not found (set HLSM_SHARED): integration test skipped";
    }
    return "";
  }
};

}  // namespace hlsm::testing
