// Argument checks of seed 000's kernels (gradient templates and asc descriptors), shared by both
// backends.
#include <string>

#include "engine/core/error.h"
#include "engine/kernels/backend.h"
#include "engine/kernels/backend_checks.h"

namespace vkp {

using checks::check_image_shape;
using checks::require_bytes;

void Backend::edge_gradients(const Buffer& image, const Buffer* mask, Buffer& vertical, Buffer& horizontal,
                             const ImageShape& shape) {
  require_frame("edge_gradients");
  check_image_shape(shape, "edge_gradients");
  require_bytes(image, gray_bytes(shape.pixels()), "edge_gradients image");
  if (mask != nullptr) {
    require_bytes(*mask, gray_bytes(shape.pixels()), "edge_gradients mask");
    require(mask != &vertical && mask != &horizontal, "edge_gradients: the mask must not be an output");
  }
  require_bytes(vertical, edge_plane_bytes(shape.pixels()), "edge_gradients vertical");
  require_bytes(horizontal, edge_plane_bytes(shape.pixels()), "edge_gradients horizontal");
  require(&vertical != &horizontal && &image != &vertical && &image != &horizontal,
          "edge_gradients: image, vertical and horizontal must be different buffers");
  run_edge_gradients(image, mask, vertical, horizontal, shape);
}

void Backend::integral_image(const Buffer& plane, Buffer& integral, const IntegralImageParams& params) {
  require_frame("integral_image");
  check_image_shape(params.image, "integral_image");
  require(params.input == IntegralInput::Gray8 || params.input == IntegralInput::Plane16,
          "integral_image: input must be Gray8 or Plane16");
  const size_t pixels = params.image.pixels();
  require_bytes(plane, params.input == IntegralInput::Gray8 ? gray_bytes(pixels) : edge_plane_bytes(pixels),
                "integral_image plane");
  require_bytes(integral, integral_image_bytes(params.image), "integral_image integral");
  require(&plane != &integral, "integral_image: plane and integral must be different buffers");
  run_integral_image(plane, integral, params);
}

void Backend::template_scores(const Buffer& gradient_integral, const Buffer& mask_integral, const Buffer& horizontal,
                              const Buffer& windows, const Buffer& templates, const Buffer& codebook,
                              const TemplateScoreParams& params, Buffer& scores) {
  require_frame("template_scores");
  check_image_shape(params.image, "template_scores");
  params.validate();
  const size_t n = static_cast<size_t>(params.windows);
  require_bytes(gradient_integral, integral_image_bytes(params.image), "template_scores gradient_integral");
  require_bytes(mask_integral, integral_image_bytes(params.image), "template_scores mask_integral");
  require_bytes(horizontal, edge_plane_bytes(params.image.pixels()), "template_scores horizontal");
  require_bytes(windows, n * sizeof(TemplateWindow), "template_scores windows");
  require_bytes(templates, static_cast<size_t>(params.templates) * kTemplateFeatureLength * sizeof(float),
                "template_scores templates");
  require_bytes(codebook, kCodebookWords * 4, "template_scores codebook");
  require_bytes(scores, n * sizeof(TemplateScore), "template_scores scores");
  for (const Buffer* in : {&gradient_integral, &mask_integral, &horizontal, &windows, &templates, &codebook})
    require(in != &scores, "template_scores: scores must not alias an input");
  run_template_scores(gradient_integral, mask_integral, horizontal, windows, templates, codebook, params, scores);
}

}  // namespace vkp
