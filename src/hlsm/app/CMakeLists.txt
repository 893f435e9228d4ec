add_executable(hlsm
  main.cpp
  data_command.cpp
  sim_command.cpp
  map_command.cpp
  eval_command.cpp
  train_command.cpp
  subgoals_command.cpp
  subgoal_model_options.cpp
)
target_link_libraries(hlsm PRIVATE hlsm_alfred hlsm_env hlsm_sim hlsm_mapping hlsm_learning hlsm_eval hlsm_highlevel hlsm_training CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
