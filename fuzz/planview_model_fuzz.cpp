// Plan-view model files (models/planview.json, as `vkpeople detect --method planview --model`
// and the planview detector read them): parsed from memory, validated, and the SVM evaluated on
// one feature vector, which reads every support vector an index names.
#include <vector>

#include "engine/planview/planview_model.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string name = "fuzz-input.json";
  const std::string text = vkp::fuzz::input_text(data, size);
  vkp::fuzz::expect_clean(
      [&] {
        const vkp::planview::Model m = vkp::planview::parse_model(text, name);
        const std::vector<double> x = m.scaled(std::vector<double>(static_cast<size_t>(m.features()), 0.5));
        m.classify(x);
        m.person_score(x);
      },
      name);
  return 0;
}
