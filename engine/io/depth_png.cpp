#include <vkpeople/io.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/image_file.h"

namespace vkp {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw io_error(path + ": " + what); }

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

cv::Mat read_image(const std::string& path) {
  const cv::Mat img = read_image_file(path, cv::IMREAD_UNCHANGED);
  if (img.type() != CV_16UC1)
    fail(path, "depth PNG must be 16-bit single-channel (millimetres), is " + std::to_string(img.elemSize1() * 8) +
                   "-bit with " + std::to_string(img.channels()) + " channel(s)");
  return img;
}

// Millimetres as the PNG stores them; anything not representable is "no reading" (0). The
// limit applies after rounding, so 65.5354 m is still 65535 mm.
std::uint16_t to_mm(float depth_m) {
  if (!(depth_m > 0) || !std::isfinite(depth_m)) return 0;
  const double mm = std::round(static_cast<double>(depth_m) * 1000.0);
  return mm > 65535.0 ? 0 : static_cast<std::uint16_t>(mm);
}

}  // namespace

DepthFrame read_depth_png(const std::string& path, const Intrinsics& camera) {
  const cv::Mat img = read_image(path);
  if (img.cols != camera.width || img.rows != camera.height)
    fail(path, "depth PNG is " + size_text(img.cols, img.rows) + " but the camera is " +
                   size_text(camera.width, camera.height));
  DepthFrame f;
  f.width = img.cols;
  f.height = img.rows;
  f.depth_m.resize(static_cast<std::size_t>(img.cols) * img.rows);
  for (int y = 0; y < img.rows; ++y) {
    const auto* row = img.ptr<std::uint16_t>(y);
    for (int x = 0; x < img.cols; ++x)
      f.depth_m[static_cast<std::size_t>(y) * img.cols + x] =
          row[x] == 0 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(row[x]) / 1000.0f;
  }
  f.camera = camera;
  f.source = path;
  return f;
}

void write_depth_png(const std::string& path, const DepthFrame& frame) {
  // imwrite picks the codec by extension, and only PNG keeps 16 bits here.
  if (lower_extension(path) != ".png") fail(path, "depth image must be written as .png");
  if (frame.width <= 0 || frame.height <= 0 ||
      frame.depth_m.size() != static_cast<std::size_t>(frame.width) * frame.height)
    fail(path, "cannot write a depth frame of " + size_text(frame.width, frame.height) + " with " +
                   std::to_string(frame.depth_m.size()) + " values");
  cv::Mat img(frame.height, frame.width, CV_16UC1);
  for (int y = 0; y < frame.height; ++y) {
    auto* row = img.ptr<std::uint16_t>(y);
    for (int x = 0; x < frame.width; ++x) row[x] = to_mm(frame.at(x, y));
  }
  write_image_atomically(path, img);
}

}  // namespace vkp
