#pragma once
// The language the tokenizer may learn from: the train split's alone (the data rule,
// docs/language.md). Valid and test text is never read here.

#include <string>
#include <vector>

#include "hlsm/alfred/dataset.h"

namespace hlsm {

// Every annotation's task_desc and high_descs of train's distinct trajectories, in
// split-file order (each annotation's task_desc, then its high_descs).
std::vector<std::string> train_split_text(const AlfredData& data);

}  // namespace hlsm
