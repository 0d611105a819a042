// Thermal and colour images from files, as SensorFrame holds them.
#include <cstring>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <vkpeople/io.hpp>

#include "engine/core/error.h"
#include "engine/io/image_file.h"

namespace vkp {

namespace {

// Infrared cameras that write JPEG (LLVIP's) store their grey image in three equal channels. A
// colour or pseudo-colour picture (channels that differ) is refused: its luma is not the sensor's value.
cv::Mat grey_of_equal_channels(const cv::Mat& raw, const std::string& path) {
  require_io(raw.channels() == 3 || raw.channels() == 4, path + ": a thermal image must have 1, 3 or 4 channels");
  std::vector<cv::Mat> planes;
  cv::split(raw, planes);
  for (int c = 1; c < 3; ++c)
    require_io(cv::countNonZero(planes[0] != planes[c]) == 0,
               path + ": a thermal image stored in colour channels must have equal channels (a grey image)");
  return planes[0];
}

}  // namespace

ThermalImage read_thermal_image(const std::string& path, double kelvin_per_unit) {
  require(kelvin_per_unit >= 0, "read_thermal_image kelvin_per_unit: must not be negative");
  cv::Mat raw = read_image_file(path, cv::IMREAD_UNCHANGED);
  require_io(raw.depth() == CV_8U || raw.depth() == CV_16U, path + ": a thermal image must be 8- or 16-bit");
  if (raw.channels() > 1) raw = grey_of_equal_channels(raw, path);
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
