// Writing a picture or a 16-bit map with OpenCV without ever leaving half a file behind.
#pragma once
#include <string>

#include <opencv2/core.hpp>

namespace vkp {

// Encodes img in the format of path's extension into a temporary file beside path, then renames
// it over path. Throws Error "<context><path>: cannot write the image[: why]", where context is
// e.g. the name of the parameter that gave the path; nothing is left at path or beside it on failure.
void write_image_atomically(const std::string& path, const cv::Mat& img, const std::string& context = "");

}  // namespace vkp
