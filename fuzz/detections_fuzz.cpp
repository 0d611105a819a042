// Detections files, as `vkpeople eval` reads --truth (a detections file, or the boxes of recorded
// frames) and --pred, and `vkpeople track --detections` reads its input: parsed from memory.
#include <vkpeople/io.hpp>

#include "eval/recorded_truth.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string name = "fuzz-input.json";
  const std::string text = vkp::fuzz::input_text(data, size);
  vkp::fuzz::expect_clean(
      [&] {
        if (vkp::is_recorded_truth(text)) vkp::parse_recorded_truth(text, name);
        else vkp::parse_detections(text, name);
      },
      name);
  return 0;
}
