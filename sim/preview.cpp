#include "sim/preview.h"

#include <cmath>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace vkp::sim {

namespace {

constexpr int kPanelHeight = 300;  // keeps a three-panel picture well under 1 MiB

cv::Mat depth_panel(const DepthFrame& d) {
  cv::Mat grey(d.height, d.width, CV_8UC1, cv::Scalar(0));
  float zmax = 0;
  for (float z : d.depth_m)
    if (z > zmax) zmax = z;
  for (int v = 0; v < d.height; ++v)
    for (int u = 0; u < d.width; ++u) {
      const float z = d.at(u, v);
      if (z > 0) grey.at<uint8_t>(v, u) = static_cast<uint8_t>(std::lround(1 + 254.0 * z / zmax));
    }
  cv::Mat c;
  cv::applyColorMap(grey, c, cv::COLORMAP_JET);
  c.setTo(cv::Scalar(0, 0, 0), grey == 0);  // no reading: black
  return c;
}

cv::Mat thermal_panel(const cv::Mat& t16) {
  double lo, hi;
  cv::minMaxLoc(t16, &lo, &hi);
  cv::Mat grey, c;
  t16.convertTo(grey, CV_8UC1, 255.0 / std::max(1.0, hi - lo), -lo * 255.0 / std::max(1.0, hi - lo));
  cv::applyColorMap(grey, c, cv::COLORMAP_INFERNO);
  return c;
}

void draw_boxes(cv::Mat& img, const FrameDetections& truth, double scale) {
  for (const auto& d : truth.detections) {
    const cv::Rect r(static_cast<int>(d.box.u * scale), static_cast<int>(d.box.v * scale),
                     static_cast<int>(d.box.w * scale), static_cast<int>(d.box.h * scale));
    const cv::Scalar colour = d.visible.value_or(0) > 0.5 ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 255, 255);
    cv::rectangle(img, r, colour, 1);
    const std::string label = std::to_string(d.id.value_or(-1)) + " " + d.pose;
    cv::putText(img, label, {r.x + 2, std::max(10, r.y - 3)}, cv::FONT_HERSHEY_SIMPLEX, 0.35, colour, 1, cv::LINE_AA);
  }
}

cv::Mat fit(const cv::Mat& img) {
  cv::Mat out;
  const double s = static_cast<double>(kPanelHeight) / img.rows;
  cv::resize(img, out, {static_cast<int>(std::lround(img.cols * s)), kPanelHeight}, 0, 0,
             s > 1 ? cv::INTER_NEAREST : cv::INTER_AREA);
  return out;
}

void caption(cv::Mat& img, const std::string& text) {
  cv::putText(img, text, {6, kPanelHeight - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace

cv::Mat preview_image(const Scenario& s, const RenderedFrame& f) {
  std::vector<cv::Mat> panels;
  const double scale = static_cast<double>(kPanelHeight) / f.depth.height;
  cv::Mat depth = fit(depth_panel(f.depth));
  draw_boxes(depth, f.truth, scale);
  caption(depth, s.depth_sensor == DepthSensor::kStereo ? "depth (true, left view)" : "depth");
  panels.push_back(depth);
  cv::Mat image;
  std::string what;
  if (!f.color.empty()) {
    image = f.color, what = "colour";
  } else if (!f.left.empty()) {
    cv::cvtColor(f.left, image, cv::COLOR_GRAY2BGR), what = "left";
  } else if (!f.amplitude.empty()) {
    cv::Mat a8;
    f.amplitude.convertTo(a8, CV_8UC1, 255.0 / 8000.0);
    cv::cvtColor(a8, image, cv::COLOR_GRAY2BGR), what = "amplitude";
  }
  if (!image.empty()) {
    image = fit(image);
    caption(image, what);
  }
  if (!image.empty()) draw_boxes(image, f.truth, scale), panels.push_back(image);
  if (!f.thermal.empty()) {
    cv::Mat t = fit(thermal_panel(f.thermal));
    caption(t, "thermal (own view)");
    panels.push_back(t);
  }
  cv::Mat out;
  cv::hconcat(panels, out);
  return out;
}

}  // namespace vkp::sim
