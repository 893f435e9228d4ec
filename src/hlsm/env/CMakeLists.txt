add_library(hlsm_env
  action.cpp
)
# hlsm_alfred for the episode oracle's goal check (episode_oracle.h).
target_link_libraries(hlsm_env PUBLIC hlsm_core hlsm_alfred)
