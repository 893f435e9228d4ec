# ALFRED's action semantics on a compiled scene, and the episode set-up.
add_library(hlsm_sim_world
  episode_check.cpp
  episode_setup.cpp
  world.cpp
)
target_link_libraries(hlsm_sim_world
  PUBLIC hlsm_sim_scene hlsm_alfred hlsm_env
  PRIVATE nlohmann_json::nlohmann_json)
