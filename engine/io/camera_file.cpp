#include <vkpeople/io.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/core/error.h"
#include "engine/geometry/focal_length_check.h"
#include "engine/io/camera_text_check.h"
#include "engine/io/file_io.h"
#include "engine/io/printable_text.h"

namespace vkp {

namespace {

constexpr int kMaxSide = 100'000;  // beyond any sensor; keeps width*height far from overflow

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw io_error(path + ": " + what); }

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

// OpenCV allocates the rows x cols a matrix claims before it reads the data, so the claim is
// checked first: a few bytes of file must not make us allocate gigabytes.
cv::Mat small_matrix(const cv::FileNode& node, const char* key, int max_values, const std::string& path) {
  const cv::FileNode rows = node["rows"], cols = node["cols"];
  if (!rows.isInt() || !cols.isInt() || static_cast<int>(rows) < 1 || static_cast<int>(cols) < 1 ||
      static_cast<long long>(static_cast<int>(rows)) * static_cast<int>(cols) > max_values)
    fail(path, std::string(key) + " must be an OpenCV matrix (rows, cols, dt, data) of at most " +
                   std::to_string(max_values) + " values");
  cv::Mat m;
  node >> m;
  return m;
}

Intrinsics from_matrix(const cv::FileNode& root, const std::string& path) {
  if (!root["camera_matrix"].isMap()) fail(path, "camera_matrix is not an OpenCV matrix (rows, cols, dt, data)");
  cv::Mat m = small_matrix(root["camera_matrix"], "camera_matrix", 9, path);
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
  if (const std::string why = implausible_focal_length(k); !why.empty()) fail(path, why);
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

std::vector<double> reals(const cv::FileNode& node, const char* key, size_t n, const std::string& path,
                          const std::string& section) {
  const cv::FileNode v = node[key];
  if (!v.isSeq() || v.size() != n)
    fail(path, section + key + " must be a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const auto& e : v) {
    if (!e.isReal() && !e.isInt()) fail(path, section + key + " must hold numbers");
    out.push_back(static_cast<double>(e));
  }
  return out;
}

Pose read_pose(const cv::FileNode& node, const std::string& path, const std::string& section) {
  if (!node.isMap()) fail(path, section + "must be a map with rotation and translation");
  const auto r = reals(node, "rotation", 9, path, section), t = reals(node, "translation", 3, path, section);
  Pose p;
  for (int i = 0; i < 9; ++i) p.rotation(i / 3, i % 3) = r[i];
  p.translation = {t[0], t[1], t[2]};
  // A rotation's rows are orthonormal; a typo in one entry must not pass silently.
  if (!(p.rotation * p.rotation.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-4) ||
      p.rotation.determinant() < 0)
    fail(path, section + "rotation is not a rotation matrix");
  return p;
}

std::optional<Distortion> read_distortion(const cv::FileNode& root, const std::string& path) {
  std::vector<double> d;
  if (!root["distortion"].isNone()) {
    d = reals(root, "distortion", 5, path, "");
  } else if (root["distortion_coefficients"].isMap()) {
    cv::Mat m = small_matrix(root["distortion_coefficients"], "distortion_coefficients", 14, path);
    m.convertTo(m, CV_64F);
    if (m.total() < 4) fail(path, "distortion_coefficients must hold at least 4 values");
    for (size_t i = 0; i < 5; ++i) d.push_back(i < m.total() ? m.at<double>(static_cast<int>(i)) : 0.0);
  } else {
    return std::nullopt;
  }
  return Distortion{d[0], d[1], d[2], d[3], d[4]};
}

Intrinsics read_intrinsics(const cv::FileNode& root, const std::string& path) {
  Intrinsics k = root["camera_matrix"].isNone() ? from_keys(root, path) : from_matrix(root, path);
  validate(k, path);
  return k;
}

CameraSetup read_setup_node(const cv::FileNode& root, const std::string& path) {
  CameraSetup s;
  s.depth = PinholeCamera(read_intrinsics(root, path), read_distortion(root, path));
  if (const cv::FileNode st = root["stereo"]; !st.isNone()) {
    if (!st.isMap()) fail(path, "stereo must be a map with baseline");
    const double b = real(st, "baseline", path);
    if (!(b > 0 && std::isfinite(b))) fail(path, "stereo: baseline must be positive (metres)");
    s.stereo = StereoRig{s.depth, b};
  }
  if (const cv::FileNode th = root["thermal"]; !th.isNone()) {
    if (!th.isMap()) fail(path, "thermal must be a map");
    const Intrinsics k = from_keys(th, path);
    validate(k, path + " (thermal)");
    s.thermal = ThermalCamera{PinholeCamera(k), read_pose(th, path, "thermal: ")};
  }
  if (const cv::FileNode w = root["camera_to_world"]; !w.isNone()) s.camera_to_world = read_pose(w, path, "camera_to_world: ");
  return s;
}

void write_intrinsics(cv::FileStorage& fs, const Intrinsics& k) {
  fs << "fx" << k.fx << "fy" << k.fy << "cx" << k.cx << "cy" << k.cy << "width" << k.width << "height" << k.height;
}

void write_pose(cv::FileStorage& fs, const Pose& p) {
  fs << "rotation" << "[";
  for (int i = 0; i < 9; ++i) fs << p.rotation(i / 3, i % 3);
  fs << "]" << "translation" << "[" << p.translation.x() << p.translation.y() << p.translation.z() << "]";
}

void write_setup_node(cv::FileStorage& fs, const CameraSetup& s) {
  write_intrinsics(fs, s.depth.intrinsics());
  if (const auto& d = s.depth.distortion(); d && d->any())
    fs << "distortion" << "[" << d->k1 << d->k2 << d->p1 << d->p2 << d->k3 << "]";
  if (s.stereo) fs << "stereo" << "{" << "baseline" << s.stereo->baseline_m << "}";
  if (s.thermal) {
    fs << "thermal" << "{";
    write_intrinsics(fs, s.thermal->camera.intrinsics());
    write_pose(fs, s.thermal->to_thermal);
    fs << "}";
  }
  if (s.camera_to_world) {
    fs << "camera_to_world" << "{";
    write_pose(fs, *s.camera_to_world);
    fs << "}";
  }
}

void write_storage(const std::filesystem::path& temp, const CameraSetup& setup, const std::string& path) {
  try {
    cv::FileStorage fs(temp.string(), cv::FileStorage::WRITE);
    if (!fs.isOpened()) fail(path, "cannot open for writing");
    write_setup_node(fs, setup);
    fs.release();
  } catch (const cv::Exception& e) {
    fail(path, "cannot write camera file: " + one_line(e));
  }
  if (!std::filesystem::exists(temp)) fail(path, "cannot write camera file");
}

constexpr std::uintmax_t kMaxCameraFileBytes = 1 << 20;

void check_shape(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxCameraFileBytes)
    fail(path, "not a camera file: " + std::to_string(size) + " bytes (a camera file is under 1 MiB)");
  if (const std::string why = camera_text_problem(read_file_bytes(path)); !why.empty()) fail(path, why);
}

}  // namespace

CameraSetup read_camera_setup(const std::string& path) {
  if (!file_exists(path)) fail(path, "no such file");
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) == 0)
    fail(path, "empty camera file");
  check_shape(path);
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) fail(path, "cannot read as a camera file (YAML or JSON)");
    const cv::FileNode root = fs.root();
    if (!root.isMap()) fail(path, "not a camera file: top level is not a map of keys");
    return read_setup_node(root, path);
  } catch (const Error&) {
    throw;
  } catch (const cv::Exception& e) {
    fail(path, "malformed camera file: " + one_line(e));
  } catch (const std::exception& e) {
    // OpenCV's parser lets standard exceptions through (std::length_error on some malformed files).
    fail(path, "malformed camera file: " + printable(e.what()));
  }
}

Intrinsics read_camera_file(const std::string& path) { return read_camera_setup(path).depth.intrinsics(); }

void write_camera_setup(const std::string& path, const CameraSetup& setup) {
  const std::string ext = lower_extension(path);
  if (ext != ".yml" && ext != ".yaml" && ext != ".json")
    fail(path, "camera file must end in .yml, .yaml or .json, not '" + ext + "'");
  validate(setup.depth.intrinsics(), path);
  if (setup.thermal) validate(setup.thermal->camera.intrinsics(), path + " (thermal)");
  replace_file_atomically(path, temp_path_keeping_extension(path),
                          [&](const std::filesystem::path& temp) { write_storage(temp, setup, path); });
}

void write_camera_file(const std::string& path, const Intrinsics& k) { write_camera_setup(path, {PinholeCamera(k)}); }

}  // namespace vkp
