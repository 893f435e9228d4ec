add_library(hlsm_alfred
  data_check.cpp
  dataset.cpp
  goal_conditions.cpp
  json_fields.cpp
  json_reader.cpp
  layout.cpp
  metrics.cpp
  results_file.cpp
  split.cpp
  split_stats.cpp
  task_type.cpp
  trajectory.cpp
  trajectory_reader.cpp
)
target_link_libraries(hlsm_alfred
  # PUBLIC for json_fields.h, which exposes nlohmann::json.
  PUBLIC hlsm_core nlohmann_json::nlohmann_json
  PRIVATE simdjson::simdjson)
