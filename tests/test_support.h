#pragma once
// Shared helpers for the tests: temporary directories, and finding the shared data for
// integration tests (which skip, saying why, when it is absent).

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace hlsm::testing {

// A fresh directory, removed with everything in it when the object goes.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("hlsm_test_" + std::to_string(rd()) + "_" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Writes `contents` to `relative` (creating directories) and returns its full path.
  std::filesystem::path write(const std::string& relative, const std::string& contents) const {
    const auto full = path_ / relative;
    std::filesystem::create_directories(full.parent_path());
    std::ofstream(full, std::ios::binary) << contents;
    return full;
  }

 private:
  std::filesystem::path path_;
};

// The shared directory of the test environment (HLSM_SHARED, set by CTest), if present.
inline std::optional<std::filesystem::path> shared_data() {
  const char* env = std::getenv("HLSM_SHARED");
  const std::filesystem::path dir = env != nullptr && *env != '\0' ? env : "../shared";
  if (std::filesystem::is_directory(dir / "alfred" / "json_2.1.0")) {
    return dir;
  }
  return std::nullopt;
}

// The scene cache of the integration tests: HLSM_TEST_SCENES, which CTest sets to the one
// cache its scenes.build fixture compiled the 120 floor plans into; else (a test run by hand)
// a fresh temporary directory, which SceneLibrary::open then builds into.
class SceneCache {
 public:
  SceneCache() {
    if (const char* env = std::getenv("HLSM_TEST_SCENES"); env != nullptr && *env != '\0') {
      path_ = env;
    } else {
      temp_ = std::make_unique<TempDir>();
      path_ = temp_->path();
    }
  }

  const std::filesystem::path& path() const { return path_; }

 private:
  std::unique_ptr<TempDir> temp_;
  std::filesystem::path path_;
};

}  // namespace hlsm::testing

// Skips the current test, saying so, when the shared ALFRED data is not available.
#define HLSM_REQUIRE_SHARED_DATA(var)                                                  \
  const auto var##_opt = ::hlsm::testing::shared_data();                               \
  if (!var##_opt) {                                                                    \
    GTEST_SKIP() << "shared data not found (set HLSM_SHARED to the directory holding " \
                    "alfred/ and ai2thor/): integration test skipped";                 \
  }                                                                                    \
  const std::filesystem::path var = *var##_opt
