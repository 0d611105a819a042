// 8-bit grey stereo views in and 16-bit disparity maps out, the image side of `vkpeople disparity`.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/kernels/image_layout.h"

namespace vkp {

// A tightly packed row-major 8-bit image (grey level or mask).
struct GrayImage {
  ImageShape shape;
  std::vector<uint8_t> pixels;
  uint8_t at(int x, int y) const { return pixels[static_cast<size_t>(y) * shape.width + x]; }
};

// A disparity map as the kernels write it: round(kDisparityScale * d), 0 = no match.
struct DisparityMap {
  ImageShape shape;
  std::vector<uint16_t> values;
  uint16_t at(int x, int y) const { return values[static_cast<size_t>(y) * shape.width + x]; }
};

// The same pixels as a cv::Mat header (no copy; OpenCV callers must only read it) and back
// (a copy; Error unless the Mat is 8-bit single-channel), for the OpenCV-based parts.
cv::Mat as_mat(const GrayImage& image);
GrayImage to_gray_image(const cv::Mat& image);

// Reads PNG/PPM/PGM (anything OpenCV decodes) as 8-bit grey; colour is converted by OpenCV's
// luminance weights, 16-bit images are rejected. Throws Error "path: ..." (missing, unreadable,
// empty, wrong depth).
GrayImage read_gray_image(const std::string& path);

// Both views of a rectified pair, checked to have the same size.
struct StereoPair {
  GrayImage left;
  GrayImage right;
};
StereoPair read_stereo_pair(const std::string& left_path, const std::string& right_path);

// Writes the map as a single-channel 16-bit PNG, atomically (never a partial file).
void write_disparity_png(const std::string& path, const DisparityMap& map);

// Reads a 16-bit disparity PNG as write_disparity_png writes it.
DisparityMap read_disparity_png(const std::string& path);

}  // namespace vkp
