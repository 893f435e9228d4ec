add_library(hlsm_agent
  hierarchical_agent.cpp
)
target_link_libraries(hlsm_agent PUBLIC hlsm_highlevel hlsm_lowlevel hlsm_perception)
