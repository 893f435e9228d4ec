# The high-level controllers: oracle subgoals from the expert plan, and HLSM's learned one
# (the subgoal model, LibTorch).
add_library(hlsm_highlevel
  learned_high_level.cpp
  oracle_high_level.cpp
)
target_link_libraries(hlsm_highlevel PUBLIC hlsm_mapping hlsm_nn)
