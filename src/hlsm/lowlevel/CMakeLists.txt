add_library(hlsm_lowlevel
  explore_skill.cpp
  exploration.cpp
  go_for_skill.cpp
  go_to_skill.cpp
  interact_skill.cpp
  interaction_mask.cpp
  interaction_pose.cpp
  primitive_skills.cpp
  skill.cpp
  value_iteration_planner.cpp
)
target_link_libraries(hlsm_lowlevel PUBLIC hlsm_mapping)
