#include "engine/thermal/thermal_detector.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"

namespace vkp::thermal {

std::vector<ThermalFilter> bank_in_units(const Part& part, const ThermalImage& image) {
  std::vector<ThermalFilter> bank = part.bank;
  if (!image.radiometric()) return bank;
  const float per_unit = static_cast<float>(image.kelvin_per_unit);
  for (ThermalFilter& f : bank) f.mean /= per_unit, f.spread /= per_unit;
  return bank;
}

ThermalImage automatic_gain(const ThermalImage& r) {
  std::vector<uint16_t> sorted = r.values;
  require(!sorted.empty(), "automatic_gain: an empty image");
  std::sort(sorted.begin(), sorted.end());
  const double lo = sorted[sorted.size() / 100], hi = sorted[sorted.size() - 1 - sorted.size() / 200];
  ThermalImage out{r.shape, std::vector<uint16_t>(r.values.size()), 0};
  for (size_t i = 0; i < r.values.size(); ++i)
    out.values[i] = static_cast<uint16_t>(std::clamp(std::lround(255.0 * (r.values[i] - lo) / std::max(1.0, hi - lo)), 0L, 255L));
  return out;
}

Filtered filter_image(Backend& backend, const ThermalImage& image, const std::vector<ThermalFilter>& bank) {
  const size_t n = image.shape.pixels();
  require(n > 0 && image.values.size() == n, "thermal image: " + std::to_string(image.values.size()) +
                                                 " values for a " + std::to_string(image.shape.width) + "x" +
                                                 std::to_string(image.shape.height) + " image");
  std::vector<uint16_t> padded(thermal_image_bytes(n) / 2, 0);
  std::copy(image.values.begin(), image.values.end(), padded.begin());
  const std::unique_ptr<Buffer> in = backend.create_buffer(thermal_image_bytes(n));
  const std::unique_ptr<Buffer> filters = backend.create_buffer(bank.size() * sizeof(ThermalFilter));
  const std::unique_ptr<Buffer> out = backend.create_buffer(thermal_response_bytes(n));
  Filtered f{image.shape, std::vector<float>(n), {}};
  {
    Frame frame = backend.begin_frame();
    backend.upload(*in, padded.data(), padded.size() * 2);
    backend.upload(*filters, bank.data(), bank.size() * sizeof(ThermalFilter));
    backend.thermal_filter(*in, *filters, {image.shape, static_cast<int>(bank.size())}, *out);
    f.times = frame.submit();
  }
  backend.download(*out, f.response.data(), n * 4);
  return f;
}

ImagePeople detect_people(Backend& backend, const Model& model, const std::string& model_name,
                          const ThermalImage& image) {
  const Part& part = model.part_for(image.radiometric(), model_name);
  ImagePeople out;
  out.filtered = filter_image(backend, image, bank_in_units(part, image));
  out.people = warm_people(out.filtered.response, image.shape, part.rules);
  return out;
}

}  // namespace vkp::thermal
