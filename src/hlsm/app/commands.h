#pragma once
// The subcommands of the `hlsm` program, each registering itself on the CLI11 app.

namespace CLI {
class App;
}

namespace hlsm {

// `hlsm data stats`, `hlsm data check` and `hlsm data subgoals`.
void add_data_commands(CLI::App& app);

// `hlsm sim build`, `hlsm sim replay`, `hlsm sim state`.
void add_sim_commands(CLI::App& app);

// `hlsm map replay`.
void add_map_commands(CLI::App& app);

// `hlsm eval`.
void add_eval_commands(CLI::App& app);

// `hlsm train language`, `hlsm train subgoals`.
void add_train_commands(CLI::App& app);

// `hlsm subgoals eval`.
void add_subgoals_commands(CLI::App& app);

}  // namespace hlsm
