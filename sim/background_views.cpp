#include "sim/background_views.h"

#include "engine/core/error.h"
#include "sim/random.h"
#include "sim/renderer.h"
#include "sim/shading.h"
#include "sim/stereo_model.h"

namespace vkp::sim {

BackgroundViews render_background_views(const Scenario& s) {
  require(s.depth_sensor == DepthSensor::kStereo, "scenario " + s.name + " has no stereo views to render empty");
  const View left = depth_view(s);
  require(!s.path, "scenario " + s.name + ": a moving camera has no fixed background view");
  std::mt19937_64 ln = make_rng(sensor_seed(s), kWholeRun, Stream::kLeftNoise);
  std::mt19937_64 rn = make_rng(sensor_seed(s), kWholeRun, Stream::kRightNoise);
  BackgroundViews v;
  v.left = grey_image(s.scene, render(s.scene, left), s.shading, ln);
  v.right = grey_image(s.scene, render(s.scene, right_view(left, s.stereo.baseline_m)), s.shading, rn);
  return v;
}

std::vector<std::pair<std::string, std::string>> background_files(const Scenario& s) {
  if (s.depth_sensor != DepthSensor::kStereo) return {};
  return {{"background_left", "background_left.png"}, {"background_right", "background_right.png"}};
}

}  // namespace vkp::sim
