# The tokenizer of HLSM's language encoder (docs/language.md): no LibTorch here.
add_library(hlsm_language
  basic_tokenizer.cpp
  train_text.cpp
  utf8.cpp
  vocabulary.cpp
  wordpiece.cpp
  wordpiece_trainer.cpp
)
target_link_libraries(hlsm_language PUBLIC hlsm_core hlsm_alfred)
