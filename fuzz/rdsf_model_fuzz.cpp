// RDSF model files (models/rdsf.json, as `vkpeople detect --model` and the rdsf detector read
// them): parsed from memory and validated.
#include "engine/rdsf/rdsf_model.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string name = "fuzz-input.json";
  const std::string text = vkp::fuzz::input_text(data, size);
  vkp::fuzz::expect_clean([&] { vkp::rdsf::pack_weak_classifiers(vkp::rdsf::parse_model(text, name)); }, name);
  return 0;
}
