# The compiled scene (its type and JSON form) and the rules of receptacle types.
add_library(hlsm_sim_scene
  receptacle_rules.cpp
  scene_asset.cpp
)
target_link_libraries(hlsm_sim_scene PUBLIC hlsm_core PRIVATE nlohmann_json::nlohmann_json)
