#include "engine/io/image_file.h"

#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"

namespace vkp {

namespace {

// libpng reports a damaged file on stderr itself before OpenCV returns an empty image, so a PNG
// is walked here first: the signature, then chunks (length, type, data, CRC) that each fit in the
// file, up to IEND. "" when the structure is whole, else what is wrong.
std::string png_structure_problem(const std::string& bytes) {
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  size_t at = signature.size();
  while (at + 8 <= bytes.size()) {
    const auto byte = [&](size_t i) { return static_cast<uint32_t>(static_cast<unsigned char>(bytes[i])); };
    const uint64_t length = byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
    const std::string type = bytes.substr(at + 4, 4);
    if (at + 12 + length > bytes.size()) return "truncated in its " + type + " chunk";
    if (type == "IEND") return "";
    at += 12 + length;
  }
  return "truncated: no IEND chunk";
}

bool is_png(const std::string& bytes) { return bytes.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0; }

}  // namespace

cv::Mat read_image_file(const std::string& path, int flags) {
  require_io(file_exists(path), path + ": no such file");
  const std::string bytes = read_file_bytes(path);
  if (is_png(bytes)) {
    const std::string problem = png_structure_problem(bytes);
    require_io(problem.empty(), path + ": not a whole PNG (" + problem + ")");
  }
  cv::Mat img;
  try {
    img = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), flags);
  } catch (const cv::Exception& e) {
    throw io_error(path + ": cannot read as an image: " + e.err);
  }
  require_io(!img.empty(), path + ": cannot read as an image (empty, truncated or not PNG/PPM/PGM)");
  return img;
}

void write_image_atomically(const std::string& path, const cv::Mat& img, const std::string& context) {
  const std::string failed = context + path + ": cannot write the image";
  replace_file_atomically(path, temp_path_keeping_extension(path), [&](const std::filesystem::path& temp) {
    bool ok = false;
    try {
      ok = cv::imwrite(temp.string(), img);
    } catch (const cv::Exception& e) {
      throw io_error(failed + ": " + e.err);
    }
    require_io(ok, failed);
  });
}

}  // namespace vkp
