#include "engine/stereo/stereo_image.h"

#include <cstring>
#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/image_file.h"

namespace vkp {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw io_error(path + ": " + what); }

std::string size_text(const ImageShape& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }


}  // namespace

cv::Mat as_mat(const GrayImage& image) {
  return cv::Mat(image.shape.height, image.shape.width, CV_8UC1, const_cast<uint8_t*>(image.pixels.data()));
}

GrayImage to_gray_image(const cv::Mat& image) {
  require(image.type() == CV_8UC1, "to_gray_image: expected an 8-bit single-channel image");
  GrayImage g{{image.cols, image.rows}, std::vector<uint8_t>(static_cast<size_t>(image.cols) * image.rows)};
  for (int y = 0; y < image.rows; ++y)
    std::memcpy(&g.pixels[static_cast<size_t>(y) * image.cols], image.ptr(y), image.cols);
  return g;
}

GrayImage read_gray_image(const std::string& path) {
  // Read unchanged first so that a 16-bit file is an error rather than silently scaled down.
  const cv::Mat raw = read_image_file(path, cv::IMREAD_UNCHANGED);
  if (raw.depth() != CV_8U)
    fail(path, "stereo view must be 8-bit (grey or colour), is " + std::to_string(raw.elemSize1() * 8) + "-bit");
  const cv::Mat grey = raw.channels() == 1 ? raw : read_image_file(path, cv::IMREAD_GRAYSCALE);
  GrayImage out;
  out.shape = {grey.cols, grey.rows};
  out.pixels.resize(out.shape.pixels());
  for (int y = 0; y < grey.rows; ++y) std::memcpy(&out.pixels[static_cast<size_t>(y) * grey.cols], grey.ptr(y), grey.cols);
  return out;
}

StereoPair read_stereo_pair(const std::string& left_path, const std::string& right_path) {
  StereoPair pair{read_gray_image(left_path), read_gray_image(right_path)};
  if (!(pair.left.shape == pair.right.shape))
    fail(right_path, "right view is " + size_text(pair.right.shape) + " but the left view (" + left_path + ") is " +
                         size_text(pair.left.shape));
  return pair;
}

void write_disparity_png(const std::string& path, const DisparityMap& map) {
  // imwrite picks the codec by extension, and only PNG keeps 16 bits here.
  if (lower_extension(path) != ".png") fail(path, "disparity map must be written as .png");
  if (map.shape.width <= 0 || map.shape.height <= 0 || map.values.size() != map.shape.pixels())
    fail(path, "cannot write a disparity map of " + size_text(map.shape) + " with " +
                   std::to_string(map.values.size()) + " values");
  const cv::Mat img(map.shape.height, map.shape.width, CV_16UC1, const_cast<uint16_t*>(map.values.data()));
  write_image_atomically(path, img);
}

DisparityMap read_disparity_png(const std::string& path) {
  const cv::Mat img = read_image_file(path, cv::IMREAD_UNCHANGED);
  if (img.type() != CV_16UC1) fail(path, "disparity PNG must be 16-bit single-channel");
  DisparityMap out;
  out.shape = {img.cols, img.rows};
  out.values.resize(out.shape.pixels());
  for (int y = 0; y < img.rows; ++y)
    std::memcpy(&out.values[static_cast<size_t>(y) * img.cols], img.ptr(y), img.cols * sizeof(uint16_t));
  return out;
}

}  // namespace vkp
