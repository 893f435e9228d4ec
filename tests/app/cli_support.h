#pragma once
// Running the built `hlsm` program from a test: its exit code and everything it printed.

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/wait.h>

namespace hlsm {

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// The built `hlsm`: HLSM_BIN (set by CTest), else beside this test program.
inline std::string hlsm_binary() {
  if (const char* bin = std::getenv("HLSM_BIN"); bin != nullptr && *bin != '\0') {
    return bin;
  }
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "hlsm").string();
}

inline RunResult run_hlsm(const std::string& args) {
  const std::string command = hlsm_binary() + " " + args + " 2>&1";
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return result;
  }
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    result.output.append(buffer.data(), n);
  }
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace hlsm
