add_library(hlsm_highlevel
  oracle_high_level.cpp
)
target_link_libraries(hlsm_highlevel PUBLIC hlsm_mapping)
