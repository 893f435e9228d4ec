# Expert replay (the fidelity measure), the expert plan's targets, and the replay report.
add_library(hlsm_sim_replay
  expert_plan.cpp
  expert_replay.cpp
  replay_text.cpp
)
target_link_libraries(hlsm_sim_replay PUBLIC hlsm_sim_render PRIVATE nlohmann_json::nlohmann_json)
