#include "host/cli/depth_drawing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "engine/io/image_file.h"

namespace vkp::cli {

namespace {

cv::Mat colour_mapped(const DepthFrame& f) {
  cv::Mat grey(f.height, f.width, CV_8U);
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const float z = f.at(x, y);
      grey.at<uint8_t>(y, x) =
          (z > 0 && std::isfinite(z)) ? static_cast<uint8_t>(std::clamp(255.0f - z * 32.0f, 1.0f, 255.0f)) : 0;
    }
  cv::Mat img;
  cv::applyColorMap(grey, img, cv::COLORMAP_JET);
  img.setTo(cv::Scalar(0, 0, 0), grey == 0);
  return img;
}

}  // namespace

void draw_detections(const std::string& path, const DepthFrame& frame, const std::vector<Detection>& detections) {
  cv::Mat img = colour_mapped(frame);
  for (const auto& d : detections) {
    if (d.box.w <= 0 || d.box.h <= 0) continue;
    const cv::Rect r(static_cast<int>(d.box.u), static_cast<int>(d.box.v), static_cast<int>(d.box.w),
                     static_cast<int>(d.box.h));
    cv::rectangle(img, r, cv::Scalar(255, 255, 255), 2);
    char label[64];
    if (d.track_id) std::snprintf(label, sizeof label, "#%d %.2f m", *d.track_id, d.center.norm());
    else std::snprintf(label, sizeof label, "%.2f m", d.center.norm());
    cv::putText(img, label, {r.x + 2, std::max(r.y - 4, 12)}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1);
  }
  write_image_atomically(path, img);
}

void draw_stereo_detections(const std::string& path, const GrayImage& left, const Detections& d) {
  const cv::Mat grey(left.shape.height, left.shape.width, CV_8U, const_cast<uint8_t*>(left.pixels.data()));
  cv::Mat img;
  cv::cvtColor(grey, img, cv::COLOR_GRAY2BGR);
  if (d.foreground && d.foreground->shape == left.shape)
    for (int y = 0; y < left.shape.height; ++y)
      for (int x = 0; x < left.shape.width; ++x)
        if (d.foreground->at(x, y) != 0) {
          cv::Vec3b& p = img.at<cv::Vec3b>(y, x);
          p = cv::Vec3b(static_cast<uint8_t>(std::min(255, p[0] / 2 + 128)), static_cast<uint8_t>(p[1] / 2),
                        static_cast<uint8_t>(p[2] / 2));
        }
  for (const ScoredWindow& w : d.windows)
    if (!w.rejected)
      cv::rectangle(img, cv::Rect(static_cast<int>(w.box.u), static_cast<int>(w.box.v), static_cast<int>(w.box.w),
                                  static_cast<int>(w.box.h)),
                    cv::Scalar(0, 220, 255), 1);
  for (const Detection& p : d.people) {
    const cv::Rect r(static_cast<int>(p.box.u), static_cast<int>(p.box.v), static_cast<int>(p.box.w),
                     static_cast<int>(p.box.h));
    cv::rectangle(img, r, cv::Scalar(0, 255, 0), 2);
    char label[64];
    std::snprintf(label, sizeof label, "%.1f m", p.center.norm());
    cv::putText(img, label, {r.x + 2, std::max(r.y - 4, 12)}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 255, 0), 1);
  }
  write_image_atomically(path, img);
}

}  // namespace vkp::cli
