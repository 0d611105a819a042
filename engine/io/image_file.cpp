#include "engine/io/image_file.h"

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"

namespace vkp {

cv::Mat read_image_file(const std::string& path, int flags) {
  require_io(file_exists(path), path + ": no such file");
  cv::Mat img;
  try {
    img = cv::imread(path, flags);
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
