// CpuBackend's kernels of seed 000: the references of kernels_cpu/edge_gradients.h,
// kernels_cpu/integral_image.h and kernels_cpu/template_scores.h on host buffers. The windows'
// boxes are checked here, where the host can read them (the shader trusts them).
#include <string>

#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/cpu_backend_internal.h"
#include "kernels_cpu/edge_gradients.h"
#include "kernels_cpu/integral_image.h"
#include "kernels_cpu/template_scores.h"

namespace vkp {

using cpu_internal::host;

void CpuBackend::run_edge_gradients(const Buffer& image, const Buffer* mask, Buffer& vertical, Buffer& horizontal,
                                    const ImageShape& shape) {
  timed("edge_gradients", [&] {
    const std::span<uint16_t> v = host(vertical).as<uint16_t>(), h = host(horizontal).as<uint16_t>();
    const std::span<const uint8_t> m =
        mask != nullptr ? std::span<const uint8_t>(host(*mask).as<uint8_t>()) : std::span<const uint8_t>();
    cpu::edge_gradients(host(image).as<uint8_t>(), m, shape, v, h, &pool_);
    // The padding half word of an odd pixel count is 0, as the shader writes it.
    const size_t n = shape.pixels(), padded = edge_plane_bytes(n) / 2;
    for (size_t i = n; i < padded; ++i) v[i] = h[i] = 0;
  });
}

void CpuBackend::run_integral_image(const Buffer& plane, Buffer& integral, const IntegralImageParams& params) {
  timed("integral_image",
        [&] { cpu::integral_image(host(plane).as<uint8_t>(), params, host(integral).as<uint32_t>(), &pool_); });
}

void CpuBackend::run_template_scores(const Buffer& gradient_integral, const Buffer& mask_integral,
                                     const Buffer& horizontal, const Buffer& windows, const Buffer& templates,
                                     const Buffer& codebook, const TemplateScoreParams& params, Buffer& scores) {
  const std::span<const TemplateWindow> boxes = host(windows).as<TemplateWindow>();
  for (int i = 0; i < params.windows; ++i) {
    const TemplateWindow& w = boxes[static_cast<size_t>(i)];
    require(w.w >= 1 && w.h >= 1 && w.x >= 0 && w.y >= 0 && w.x <= params.image.width - w.w &&
                w.y <= params.image.height - w.h,
            "template_scores: window " + std::to_string(i) + " is not inside the image");
  }
  timed("template_scores", [&] {
    const cpu::TemplateInputs in{host(gradient_integral).as<uint32_t>(), host(mask_integral).as<uint32_t>(),
                                 host(horizontal).as<uint16_t>(),        boxes,
                                 host(templates).as<float>(),            host(codebook).as<uint32_t>()};
    cpu::template_scores(in, params, host(scores).as<TemplateScore>(), &pool_);
  });
}

}  // namespace vkp
