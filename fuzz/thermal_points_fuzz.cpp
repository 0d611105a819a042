// Stereo-thermal correspondence files (thermal_points.csv, as `vkpeople calibrate stereo-thermal
// --points` reads them): parsed from memory, then written and parsed again, which must give the
// same points.
#include "engine/io/thermal_points_csv.h"
#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string name = "fuzz-input.csv";
  const std::string text = vkp::fuzz::input_text(data, size);
  vkp::fuzz::expect_clean(
      [&] {
        const auto points = vkp::parse_thermal_points_csv(text, name);
        const auto again = vkp::parse_thermal_points_csv(vkp::thermal_points_csv(points), name);
        if (again.size() != points.size()) __builtin_trap();
        for (size_t i = 0; i < points.size(); ++i)
          if (again[i].stereo != points[i].stereo || again[i].pixel != points[i].pixel) __builtin_trap();
      },
      name);
  return 0;
}
