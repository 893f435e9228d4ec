# The shapes drawn for each object and the headless EGL/OpenGL renderer.
add_library(hlsm_sim_render
  frame_images.cpp
  mesh.cpp
  renderer.cpp
)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
target_link_libraries(hlsm_sim_render
  PUBLIC hlsm_sim_world
  PRIVATE nlohmann_json::nlohmann_json OpenGL::OpenGL OpenGL::EGL)
