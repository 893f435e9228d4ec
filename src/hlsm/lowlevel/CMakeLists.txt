add_library(hlsm_lowlevel
  exploration.cpp
  interaction_mask.cpp
  interaction_pose.cpp
  value_iteration_planner.cpp
)
target_link_libraries(hlsm_lowlevel PUBLIC hlsm_mapping)
