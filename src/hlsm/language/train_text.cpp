#include "hlsm/language/train_text.h"

namespace hlsm {

std::vector<std::string> train_split_text(const AlfredData& data) {
  std::vector<std::string> text;
  for (const Trajectory& trajectory : data.load_split("train")) {
    for (const Annotation& annotation : trajectory.annotations) {
      text.push_back(annotation.task_desc);
      text.insert(text.end(), annotation.high_descs.begin(), annotation.high_descs.end());
    }
  }
  return text;
}

}  // namespace hlsm
