// The single `hlsm` command line. Every subcommand reports bad input as one clear line on
// stderr and a non-zero exit status, never a crash.

#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "hlsm/app/commands.h"
#include "hlsm/core/error.h"

int main(int argc, char** argv) {
  try {
    CLI::App app{"hlsm: HLSM (Blukis et al., CoRL 2021) on ALFRED, in C++"};
    app.require_subcommand(1);
    hlsm::add_data_commands(app);
    hlsm::add_sim_commands(app);
    hlsm::add_map_commands(app);
    hlsm::add_eval_commands(app);
    hlsm::add_train_commands(app);
    hlsm::add_subgoals_commands(app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return app.exit(e);
    }
  } catch (const hlsm::Error& e) {
    std::fprintf(stderr, "hlsm: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hlsm: unexpected error: %s\n", e.what());
    return 2;
  } catch (...) {
    std::fprintf(stderr, "hlsm: unexpected error\n");
    return 2;
  }
  return 0;
}
