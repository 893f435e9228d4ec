add_library(hlsm_core
  assignment.cpp
  camera.cpp
  error.cpp
  geometry.cpp
  npy.cpp
  object_id.cpp
  ontology.cpp
  paths.cpp
  png_image.cpp
  progress.cpp
  random.cpp
  rle_mask.cpp
  safetensors.cpp
)
target_include_directories(hlsm_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The shipped models (models/), found without a flag when run from the build tree.
set_source_files_properties(paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "HLSM_MODELS_DIR=\"${PROJECT_SOURCE_DIR}/models\"")
target_link_libraries(hlsm_core PUBLIC fmt::fmt)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(hlsm_core PUBLIC Eigen3::Eigen)
find_package(PNG REQUIRED)
target_link_libraries(hlsm_core PRIVATE PNG::PNG)
target_link_libraries(hlsm_core PRIVATE nlohmann_json::nlohmann_json)
