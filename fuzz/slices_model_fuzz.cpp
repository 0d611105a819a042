// Depth-slice model files (models/slices.json, as `vkpeople detect --method slices --model` and
// the slices detector read them): parsed from memory and validated, then the numbers the detector
// derives from them at a few depths (the template's scale, the area rule's limit).
#include "engine/slices/slices_model.h"
#include "fuzz/fuzz_support.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string name = "fuzz-input.json";
  const std::string text = vkp::fuzz::input_text(data, size);
  vkp::fuzz::expect_clean(
      [&] {
        const vkp::slices::Model m = vkp::slices::parse_model(text, name);
        for (double d : {1.0, 3.0, 9.0}) {
          const double s = m.fit.scale_a * std::log(d) + m.fit.scale_b;
          const double area = (m.regions.area_a + m.regions.area_beta) * std::exp(-m.regions.area_decay * d);
          if (std::isnan(s) || std::isnan(area)) __builtin_trap();  // validate() lets no NaN through
        }
      },
      name);
  return 0;
}
