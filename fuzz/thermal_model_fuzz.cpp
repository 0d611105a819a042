// Thermal model files (models/thermal.json, as `vkpeople thermal --model`, `detect --method
// stereo-thermal` and the thermal detector read them): parsed from memory and validated, then the
// bank's value at a few pixel values, which a model that validated must give finite and in 0..255.
#include "engine/thermal/thermal_model.h"
#include "fuzz/fuzz_support.h"
#include "kernels_cpu/thermal_filter.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string name = "fuzz-input.json";
  const std::string text = vkp::fuzz::input_text(data, size);
  vkp::fuzz::expect_clean(
      [&] {
        const vkp::thermal::Model m = vkp::thermal::parse_model(text, name);
        for (const auto* part : {&m.radiometric, &m.intensity}) {
          if (!*part) continue;
          for (const vkp::ThermalFilter& f : (*part)->bank)
            for (float v : {0.0f, f.mean, f.mean + 0.5f * f.spread, 255.0f, 30000.0f}) {
              const float g = vkp::cpu::thermal_filter_value(f, v);
              if (!(g >= 0 && g <= 255)) __builtin_trap();
            }
        }
      },
      name);
  return 0;
}
