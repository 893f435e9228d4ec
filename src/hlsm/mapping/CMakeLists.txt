add_library(hlsm_mapping
  depth_confidence.cpp
  map_images.cpp
  object_voxels.cpp
  pose_tracker.cpp
  subgoal.cpp
  subgoal_history.cpp
  voxel_map.cpp
)
target_link_libraries(hlsm_mapping PUBLIC hlsm_core hlsm_env)
