#include "engine/io/image_check.h"

#include "engine/core/error.h"

namespace vkp {

namespace {

bool starts_with(const std::string& bytes, const std::string& signature) {
  return bytes.compare(0, signature.size(), signature) == 0;
}

// As OpenCV's decoder recognises one: "P1" to "P6" and whitespace.
bool is_pnm(const std::string& bytes) {
  return bytes.size() >= 3 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '6' &&
         std::string(" \t\r\n\v\f").find(bytes[2]) != std::string::npos;
}

}  // namespace

std::string checked_image_bytes(const std::string& bytes, const std::string& path) {
  std::string problem;
  std::string out = bytes;
  if (starts_with(bytes, std::string("\x89PNG\r\n\x1a\n", 8))) problem = png_problem(bytes, out);
  else if (starts_with(bytes, "\xff\xd8\xff")) problem = jpeg_problem(bytes);
  else if (is_pnm(bytes)) problem = pnm_problem(bytes);
  else problem = "cannot read as an image: not PNG, JPEG, PGM, PPM or PBM";
  require_io(problem.empty(), path + ": " + problem);
  return out;
}

}  // namespace vkp
