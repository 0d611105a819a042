#include "engine/io/image_file.h"

#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/image_check.h"
#include "engine/io/printable_text.h"

namespace vkp {

cv::Mat read_image_file(const std::string& path, int flags) {
  require_io(file_exists(path), path + ": no such file");
  const std::string bytes = checked_image_bytes(read_file_bytes(path), path);
  cv::Mat img;
  try {
    img = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), flags);
  } catch (const cv::Exception& e) {
    throw io_error(path + ": cannot read as an image: " + printable(e.err, 200));
  } catch (const std::exception& e) {
    throw io_error(path + ": cannot read as an image: " + printable(e.what(), 200));
  }
  require_io(!img.empty(), path + ": cannot read as an image (OpenCV could not decode it)");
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
