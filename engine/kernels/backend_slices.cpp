// Argument checks of the depth-slice kernels (seed 003), shared by both backends.
#include <string>

#include "engine/core/error.h"
#include "engine/kernels/backend.h"
#include "engine/kernels/backend_checks.h"

namespace vkp {

using checks::check_image_shape;
using checks::require_bytes;

void Backend::depth_slice_codes(const Buffer& depth, Buffer& codes, const DepthSliceParams& params) {
  require_frame("depth_slice_codes");
  check_image_shape(params.image, "depth_slice_codes");
  try {
    params.validate();
  } catch (const Error& e) {
    throw Error(std::string("depth_slice_codes: ") + e.what());
  }
  require_bytes(depth, params.image.pixels() * sizeof(float), "depth_slice_codes depth");
  require_bytes(codes, gray_bytes(params.image.pixels()), "depth_slice_codes codes");
  require(&depth != &codes, "depth_slice_codes: depth and codes must be different buffers");
  run_depth_slice_codes(depth, codes, params);
}

void Backend::slice_histogram(const Buffer& codes, const ImageShape& image, Buffer& histogram) {
  require_frame("slice_histogram");
  check_image_shape(image, "slice_histogram");
  require_bytes(codes, gray_bytes(image.pixels()), "slice_histogram codes");
  require_bytes(histogram, kSliceHistogramBytes, "slice_histogram histogram");
  require(&codes != &histogram, "slice_histogram: codes and histogram must be different buffers");
  run_slice_histogram(codes, image, histogram);
}

void Backend::slice_masks(const Buffer& codes, const ImageShape& image, std::span<const SliceRange> slices,
                          Buffer& masks) {
  require_frame("slice_masks");
  check_image_shape(image, "slice_masks");
  require(slices.size() <= static_cast<size_t>(kMaxSlices),
          "slice_masks: at most " + std::to_string(kMaxSlices) + " slices, got " + std::to_string(slices.size()));
  for (size_t k = 0; k < slices.size(); ++k)
    require(slices[k].lo <= slices[k].hi && slices[k].hi < static_cast<uint32_t>(kSliceBins),
            "slice_masks: slice " + std::to_string(k) + " must have lo <= hi <= 255, got " +
                std::to_string(slices[k].lo) + ".." + std::to_string(slices[k].hi));
  require_bytes(codes, gray_bytes(image.pixels()), "slice_masks codes");
  require_bytes(masks, slice_mask_bytes(image.pixels()), "slice_masks masks");
  require(&codes != &masks, "slice_masks: codes and masks must be different buffers");
  run_slice_masks(codes, image, slices, masks);
}

}  // namespace vkp
