#include "engine/io/camera_file.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <opencv2/core.hpp>

#include "engine/error.h"
#include "engine/io/file_io.h"

namespace vkp {

namespace {

constexpr int kMaxSide = 100'000;  // beyond any sensor; keeps width*height far from overflow

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw Error(path + ": " + what); }

double real(const cv::FileNode& root, const char* key, const std::string& path) {
  const cv::FileNode n = root[key];
  if (n.isNone()) fail(path, std::string("missing key ") + key);
  if (!n.isReal() && !n.isInt()) fail(path, std::string("key ") + key + " is not a number");
  return static_cast<double>(n);
}

int side(const cv::FileNode& root, const char* key, const std::string& path) {
  const double v = real(root, key, path);
  if (!(v > 0 && v <= kMaxSide && v == std::floor(v)))
    fail(path, std::string("key ") + key + " must be a whole number of pixels in 1.." + std::to_string(kMaxSide));
  return static_cast<int>(v);
}

// OpenCV's calibration tools write image_width/image_height; hand-written files say width/height.
int side_of(const cv::FileNode& root, const char* opencv_key, const char* plain_key, const std::string& path) {
  if (!root[opencv_key].isNone()) return side(root, opencv_key, path);
  if (!root[plain_key].isNone()) return side(root, plain_key, path);
  fail(path, std::string("missing key ") + opencv_key + " (or " + plain_key + ")");
}

Intrinsics from_matrix(const cv::FileNode& root, const std::string& path) {
  if (!root["camera_matrix"].isMap()) fail(path, "camera_matrix is not an OpenCV matrix (rows, cols, dt, data)");
  cv::Mat m;
  root["camera_matrix"] >> m;
  if (m.rows != 3 || m.cols != 3 || m.channels() != 1) fail(path, "camera_matrix must be a 3x3 matrix");
  m.convertTo(m, CV_64F);
  Intrinsics k;
  k.fx = m.at<double>(0, 0);
  k.fy = m.at<double>(1, 1);
  k.cx = m.at<double>(0, 2);
  k.cy = m.at<double>(1, 2);
  k.width = side_of(root, "image_width", "width", path);
  k.height = side_of(root, "image_height", "height", path);
  return k;
}

Intrinsics from_keys(const cv::FileNode& root, const std::string& path) {
  Intrinsics k;
  k.fx = real(root, "fx", path);
  k.fy = real(root, "fy", path);
  k.cx = real(root, "cx", path);
  k.cy = real(root, "cy", path);
  k.width = side(root, "width", path);
  k.height = side(root, "height", path);
  return k;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void validate(const Intrinsics& k, const std::string& path) {
  if (!(k.fx > 0 && std::isfinite(k.fx))) fail(path, "fx must be positive, is " + number_text(k.fx));
  if (!(k.fy > 0 && std::isfinite(k.fy))) fail(path, "fy must be positive, is " + number_text(k.fy));
  if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) fail(path, "cx and cy must be finite");
  if (k.width <= 0 || k.height <= 0 || k.width > kMaxSide || k.height > kMaxSide)
    fail(path, "width and height must be in 1.." + std::to_string(kMaxSide));
}

// cv::Exception::what() is a multi-line report naming OpenCV's own source; keep the part a
// user can act on. Parse errors carry "file(line): reason" in func.
std::string one_line(const cv::Exception& e) {
  std::string msg = e.err;
  const std::size_t colon = e.func.rfind("): ");
  const std::size_t paren = colon == std::string::npos ? colon : e.func.rfind('(', colon);
  if (e.code == cv::Error::StsParseError && paren != std::string::npos)
    msg = "line " + e.func.substr(paren + 1, colon - paren - 1) + ": " + e.func.substr(colon + 3);
  for (char& c : msg)
    if (c == '\n' || c == '\r') c = ' ';
  return msg;
}

void write_storage(const std::filesystem::path& temp, const Intrinsics& k, const std::string& path) {
  try {
    cv::FileStorage fs(temp.string(), cv::FileStorage::WRITE);
    if (!fs.isOpened()) fail(path, "cannot open for writing");
    fs << "fx" << k.fx << "fy" << k.fy << "cx" << k.cx << "cy" << k.cy << "width" << k.width << "height" << k.height;
    fs.release();
  } catch (const cv::Exception& e) {
    fail(path, "cannot write camera file: " + one_line(e));
  }
  if (!std::filesystem::exists(temp)) fail(path, "cannot write camera file");
}

}  // namespace

Intrinsics read_camera_file(const std::string& path) {
  if (!file_exists(path)) fail(path, "no such file");
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) == 0)
    fail(path, "empty camera file");
  Intrinsics k;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) fail(path, "cannot read as a camera file (YAML or JSON)");
    const cv::FileNode root = fs.root();
    if (!root.isMap()) fail(path, "not a camera file: top level is not a map of keys");
    k = root["camera_matrix"].isNone() ? from_keys(root, path) : from_matrix(root, path);
  } catch (const cv::Exception& e) {
    fail(path, "malformed camera file: " + one_line(e));
  }
  validate(k, path);
  return k;
}

void write_camera_file(const std::string& path, const Intrinsics& k) {
  const std::string ext = lower_extension(path);
  if (ext != ".yml" && ext != ".yaml" && ext != ".json")
    fail(path, "camera file must end in .yml, .yaml or .json, not '" + ext + "'");
  validate(k, path);
  replace_file_atomically(path, temp_path_keeping_extension(path),
                          [&](const std::filesystem::path& temp) { write_storage(temp, k, path); });
}

}  // namespace vkp
