// Argument checks of the thermal filter bank, shared by both backends.
#include "engine/core/error.h"
#include "engine/kernels/backend.h"
#include "engine/kernels/backend_checks.h"

namespace vkp {

using checks::check_image_shape;
using checks::require_bytes;

void Backend::thermal_filter(const Buffer& image, const Buffer& bank, const ThermalFilterParams& params,
                             Buffer& response) {
  require_frame("thermal_filter");
  check_image_shape(params.image, "thermal_filter");
  require(params.filters >= 1 && params.filters <= kMaxThermalFilters,
          "thermal_filter filters: must be 1.." + std::to_string(kMaxThermalFilters));
  require_bytes(image, thermal_image_bytes(params.image.pixels()), "thermal_filter image");
  require_bytes(bank, static_cast<size_t>(params.filters) * sizeof(ThermalFilter), "thermal_filter bank");
  require_bytes(response, thermal_response_bytes(params.image.pixels()), "thermal_filter response");
  require(&response != &image && &response != &bank, "thermal_filter: the response must be a buffer of its own");
  run_thermal_filter(image, bank, params, response);
}

}  // namespace vkp
