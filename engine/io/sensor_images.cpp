// Thermal and colour images from files, as SensorFrame holds them.
#include <cstring>

#include <opencv2/imgcodecs.hpp>

#include <vkpeople/io.hpp>

#include "engine/core/error.h"
#include "engine/io/image_file.h"

namespace vkp {

ThermalImage read_thermal_image(const std::string& path, double kelvin_per_unit) {
  require(kelvin_per_unit >= 0, "read_thermal_image kelvin_per_unit: must not be negative");
  const cv::Mat raw = read_image_file(path, cv::IMREAD_UNCHANGED);
  require_io(raw.channels() == 1 && (raw.depth() == CV_8U || raw.depth() == CV_16U),
             path + ": a thermal image must be single-channel 8- or 16-bit");
  cv::Mat wide;
  raw.convertTo(wide, CV_16U);
  ThermalImage t{{wide.cols, wide.rows}, std::vector<uint16_t>(static_cast<size_t>(wide.cols) * wide.rows),
                 kelvin_per_unit};
  for (int y = 0; y < wide.rows; ++y)
    std::memcpy(&t.values[static_cast<size_t>(y) * wide.cols], wide.ptr(y), wide.cols * sizeof(uint16_t));
  return t;
}

ColorImage read_color_image(const std::string& path) {
  const cv::Mat bgr = read_image_file(path, cv::IMREAD_COLOR);  // OpenCV's channel order is B, G, R
  ColorImage c{{bgr.cols, bgr.rows}, std::vector<uint8_t>(static_cast<size_t>(bgr.cols) * bgr.rows * 3)};
  size_t i = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x, i += 3) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      c.rgb[i] = p[2], c.rgb[i + 1] = p[1], c.rgb[i + 2] = p[0];
    }
  return c;
}

}  // namespace vkp
