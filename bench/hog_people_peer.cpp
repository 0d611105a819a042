#include "bench/hog_people_peer.h"

#include <opencv2/imgproc.hpp>

#include "engine/template_asc/adaptive_windows.h"

namespace vkp::bench {

HogPeoplePeer::HogPeoplePeer(double upscale) : upscale_(upscale) {
  hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
}

std::vector<Detection> HogPeoplePeer::detect(const GrayImage& left, const PinholeCamera& camera,
                                             const FloorPlane& floor) {
  const cv::Mat view(left.shape.height, left.shape.width, CV_8U, const_cast<uint8_t*>(left.pixels.data()));
  cv::Mat input = view;
  if (upscale_ != 1.0) cv::resize(view, input, cv::Size(), upscale_, upscale_, cv::INTER_LINEAR);
  std::vector<cv::Rect> found;
  std::vector<double> weights;
  hog_.detectMultiScale(input, found, weights);
  std::vector<Detection> out;
  for (size_t i = 0; i < found.size(); ++i) {
    Detection d;
    d.box = {found[i].x / upscale_, found[i].y / upscale_, found[i].width / upscale_, found[i].height / upscale_};
    const std::optional<Eigen::Vector3d> foot =
        tmpl::floor_point_at(d.box.u + d.box.w / 2, d.box.v + d.box.h, camera, floor);
    d.center = foot ? *foot + 0.85 * floor.normal() : Eigen::Vector3d(0, 0, 0);
    d.height = 1.7;
    d.score = i < weights.size() ? weights[i] : 0.0;
    d.method = "opencv-hog";
    out.push_back(d);
  }
  return out;
}

}  // namespace vkp::bench
