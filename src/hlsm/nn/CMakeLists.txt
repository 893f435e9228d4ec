# The neural networks (LibTorch, CPU): the BERT-style language encoder (docs/language.md)
# and HLSM's subgoal model (docs/subgoal_model.md). Torch headers are included only by this
# library's sources and the headers that need them.
add_library(hlsm_nn
  bert_checkpoint.cpp
  bert_config.cpp
  bert_encoder.cpp
  compute_threads.cpp
  parameter_file.cpp
  lingunet.cpp
  subgoal_model.cpp
  subgoal_model_file.cpp
  subgoal_model_input.cpp
)
target_link_libraries(hlsm_nn PUBLIC hlsm_core hlsm_language hlsm_learning ${TORCH_LIBRARIES})
target_link_libraries(hlsm_nn PRIVATE nlohmann_json::nlohmann_json)
