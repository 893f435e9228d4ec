# Scene building from the floor plans' data and train's annotations, navigability, the
# calibration against train's recorded bboxes, and the cache of compiled scenes.
add_library(hlsm_sim_assets
  bbox_geometry.cpp
  calibration_support.cpp
  navigability.cpp
  scene_builder.cpp
  scene_library.cpp
  shape_calibration.cpp
  slice_calibration.cpp
)
target_link_libraries(hlsm_sim_assets PUBLIC hlsm_sim_replay PRIVATE nlohmann_json::nlohmann_json)
