#include "engine/stereo/stereo_depth.h"

#include "engine/core/error.h"

namespace vkp {

DepthFrame stereo_depth_frame(Backend& backend, const DisparityMap& disparity, const StereoRig& rig) {
  const ImageShape& s = disparity.shape;
  const Intrinsics& k = rig.left.intrinsics();
  require(s.width == k.width && s.height == k.height,
          "stereo depth: disparity map is " + std::to_string(s.width) + "x" + std::to_string(s.height) +
              " but the rig's camera is " + std::to_string(k.width) + "x" + std::to_string(k.height));
  require(rig.baseline_m > 0 && k.fx > 0, "stereo depth: the rig needs a positive baseline and fx");
  std::vector<uint16_t> words(disparity_bytes(s.pixels()) / 2, 0);
  std::copy(disparity.values.begin(), disparity.values.end(), words.begin());
  auto disp = backend.create_buffer(disparity_bytes(s.pixels()));
  auto depth = backend.create_buffer(s.pixels() * sizeof(float));
  backend.upload(*disp, words.data(), disparity_bytes(s.pixels()));
  Frame recording = backend.begin_frame();
  backend.disparity_to_depth(*disp, *depth, {s, k.fx * rig.baseline_m});
  recording.submit();
  DepthFrame f;
  f.width = s.width;
  f.height = s.height;
  f.depth_m.resize(s.pixels());
  backend.download(*depth, f.depth_m.data(), s.pixels() * sizeof(float));
  f.camera = k;
  f.source = "stereo";
  return f;
}

}  // namespace vkp
