# The training data of HLSM's learned models, collected on expert replays with oracle
# perception (reference §6): the shared replay, and the subgoal dataset and its file.
add_library(hlsm_learning
  oracle_replay.cpp
  subgoal_dataset.cpp
  subgoal_dataset_file.cpp
  subgoal_example.cpp
)
find_package(ZLIB REQUIRED)
target_link_libraries(hlsm_learning PUBLIC hlsm_mapping hlsm_sim hlsm_alfred PRIVATE ZLIB::ZLIB)
