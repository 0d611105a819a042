// Builds detections files in the evaluator's tests: one frame per inner vector, numbered 0, 1, ...
#pragma once
#include <vector>

#include <vkpeople/io.hpp>

namespace vkp::test {

inline DetectionsFile detections_file(const std::vector<std::vector<Detection>>& frames) {
  DetectionsFile f;
  for (size_t i = 0; i < frames.size(); ++i) f.frames.push_back({static_cast<int>(i), "", frames[i]});
  return f;
}

}  // namespace vkp::test
