add_library(hlsm_sim
  bbox_geometry.cpp
  calibration_support.cpp
  episode_check.cpp
  episode_setup.cpp
  expert_plan.cpp
  expert_replay.cpp
  frame_images.cpp
  mesh.cpp
  navigability.cpp
  receptacle_rules.cpp
  renderer.cpp
  replay_text.cpp
  scene_asset.cpp
  scene_builder.cpp
  scene_library.cpp
  shape_calibration.cpp
  sim_env.cpp
  slice_calibration.cpp
  world.cpp
)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
target_link_libraries(hlsm_sim
  PUBLIC hlsm_alfred hlsm_env
  PRIVATE nlohmann_json::nlohmann_json OpenGL::OpenGL OpenGL::EGL)
