// PNM files (PBM, PGM, PPM: P1 to P6) before OpenCV decodes them. OpenCV allocates the pixels the
// header claims before it reads them, and complains on stderr about any number it cannot read,
// so the header and any ascii data are read here first, as its decoder reads them.
#include <algorithm>
#include <cstdint>
#include <string>

#include "engine/io/image_check.h"

namespace vkp {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// One number as OpenCV's decoder reads it: whitespace and '#' comments (to the end of the line)
// before it, its digits (at most max_digits, when given), then, unless max_digits stopped it, one
// character after it that the decoder swallows, which must therefore be whitespace. False for
// anything else; `at` is then left after the number and its separator.
bool read_number(const std::string& text, std::size_t& at, std::uint64_t& value, std::size_t max_digits = 9) {
  while (at < text.size() && !is_digit(text[at])) {
    if (text[at] == '#') {
      while (at < text.size() && text[at] != '\n' && text[at] != '\r') ++at;
      ++at;  // the decoder swallows the end of the line
    } else if (is_space(text[at])) {
      ++at;
    } else {
      return false;
    }
  }
  const std::size_t start = at;
  value = 0;
  while (at < text.size() && is_digit(text[at]) && at - start < max_digits) value = value * 10 + (text[at++] - '0');
  if (at == start) return false;
  if (max_digits == 1) return true;  // P1's bits: one digit each, nothing swallowed
  if (at == text.size() || !is_space(text[at])) return false;
  ++at;
  return true;
}

}  // namespace

std::string pnm_problem(const std::string& pnm) {
  const char kind = pnm[1];
  const bool bitmap = kind == '1' || kind == '4';
  const bool binary = kind >= '4';
  std::size_t at = 2;
  std::uint64_t width = 0, height = 0, maxval = 1;
  if (!read_number(pnm, at, width) || !read_number(pnm, at, height) || (!bitmap && !read_number(pnm, at, maxval)))
    return "not a valid PNM (its header needs width, height and maxval, each followed by whitespace)";
  if (width == 0 || height == 0 || width * height > kMaxImagePixels)
    return "a PNM of " + std::to_string(width) + "x" + std::to_string(height) + " pixels (at most " +
           std::to_string(kMaxImagePixels) + ")";
  if (maxval == 0 || maxval > 65535) return "not a valid PNM (maxval " + std::to_string(maxval) + ", expected 1..65535)";
  const std::uint64_t samples = width * height * (kind == '3' || kind == '6' ? 3 : 1);
  const std::uint64_t data = pnm.size() - std::min(pnm.size(), at);
  // Ascii values need at least a digit and a separator each (P1's bits a digit), binary ones their bytes.
  const std::uint64_t need = !binary ? (bitmap ? samples : 2 * samples)
                             : bitmap ? (width + 7) / 8 * height
                                      : samples * (maxval > 255 ? 2 : 1);
  if (data < need)
    return "not a whole PNM (" + std::to_string(width) + "x" + std::to_string(height) + " needs " +
           std::to_string(need) + " bytes of data, has " + std::to_string(data) + ")";
  if (binary) return "";
  for (std::uint64_t k = 0; k < samples; ++k) {
    std::uint64_t value = 0;
    if (!read_number(pnm, at, value, bitmap ? 1 : 9))
      return "not a valid PNM (ascii value " + std::to_string(k) + " is not a number followed by whitespace)";
  }
  return "";
}

}  // namespace vkp
