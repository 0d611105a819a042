// Images through OpenCV: reading with errors that name the file, and writing without ever
// leaving half a file behind.
#pragma once
#include <string>

#include <opencv2/core.hpp>

namespace vkp {

// Encodes img in the format of path's extension into a temporary file beside path, then renames
// it over path. Throws Error "<context><path>: cannot write the image[: why]", where context is
// e.g. the name of the parameter that gave the path; nothing is left at path or beside it on failure.
// cv::imread(path, flags) of a PNG, JPEG or PNM that image_check.h has passed, with Error
// (ErrorCode::Io) "path: ..." for a missing, unreadable, malformed or other file instead of an
// empty Mat.
cv::Mat read_image_file(const std::string& path, int flags);

void write_image_atomically(const std::string& path, const cv::Mat& img, const std::string& context = "");

}  // namespace vkp
