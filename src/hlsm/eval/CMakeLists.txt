add_library(hlsm_eval
  episode_result.cpp
  report.cpp
)
target_link_libraries(hlsm_eval PUBLIC hlsm_alfred PRIVATE nlohmann_json::nlohmann_json)
