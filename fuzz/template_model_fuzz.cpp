// Template + asc model files (models/template.json, as `vkpeople detect --method template --model`
// and the template detector read them): parsed from memory and validated, then packed into the
// tables the kernels read, which a valid model must never make fail.
#include "engine/kernels/template_layout.h"
#include "engine/template_asc/template_model.h"
#include "fuzz/fuzz_support.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string name = "fuzz-input.json";
  const std::string text = vkp::fuzz::input_text(data, size);
  vkp::fuzz::expect_clean(
      [&] {
        const vkp::tmpl::Model m = vkp::tmpl::parse_model(text, name);
        std::vector<std::array<float, vkp::kTemplateFeatureLength>> features;
        for (const vkp::tmpl::PoseTemplate& t : m.templates) features.push_back(t.feature);
        try {
          const std::vector<float> packed = vkp::pack_templates(features);
          for (float v : packed)
            if (std::isnan(v)) __builtin_trap();  // validate() lets no NaN through
          (void)vkp::pack_codebook(m.codebook);
        } catch (...) {
          __builtin_trap();  // a model that validated packs
        }
      },
      name);
  return 0;
}
