add_library(hlsm_perception
  oracle_perception.cpp
)
target_link_libraries(hlsm_perception PUBLIC hlsm_mapping)
