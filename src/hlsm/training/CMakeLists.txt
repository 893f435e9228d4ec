# Training the networks (LibTorch, CPU): masked-language-model pretraining of the BERT
# encoder on train's text (docs/language.md).
add_library(hlsm_training loss_curve.cpp mlm_masking.cpp mlm_trainer.cpp subgoal_trainer.cpp
  subgoal_evaluation.cpp training_loop.cpp)
target_link_libraries(hlsm_training PUBLIC hlsm_nn hlsm_language hlsm_learning hlsm_alfred hlsm_core)
target_link_libraries(hlsm_training PRIVATE nlohmann_json::nlohmann_json)
