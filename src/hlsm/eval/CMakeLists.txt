add_library(hlsm_eval
  episode_pictures.cpp
  episode_result.cpp
  episode_runner.cpp
  report.cpp
)
target_link_libraries(hlsm_eval PUBLIC hlsm_alfred hlsm_env hlsm_agent
  PRIVATE nlohmann_json::nlohmann_json)
