// PNG files before OpenCV decodes them: walked chunk by chunk (a truncated file is refused by its
// structure), stripped of ancillary chunks, then decoded once by libpng with handlers that record
// its errors and warnings instead of printing them. OpenCV's own libpng pass over the same bytes
// then has nothing to say.
#include <png.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "engine/io/image_check.h"
#include "engine/io/printable_text.h"

namespace vkp {

namespace {

constexpr std::uint32_t kMaxSide = 100'000;

std::uint32_t be32(const std::string& bytes, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])); };
  return byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
}

// Critical chunks (an upper-case first letter: IHDR, PLTE, IDAT, IEND and any libpng must refuse)
// and tRNS, which gives OpenCV its alpha channel, are kept; the rest are only commentary.
bool kept(const std::string& type) { return (type[0] >= 'A' && type[0] <= 'Z') || type == "tRNS"; }

// The signature, then chunks (length, type, data, CRC) that each fit in the file, up to IEND.
std::string stripped_chunks(const std::string& bytes, std::string& out) {
  out = bytes.substr(0, 8);
  std::size_t at = 8;
  while (at + 8 <= bytes.size()) {
    const std::uint64_t length = be32(bytes, at);
    const std::string type = bytes.substr(at + 4, 4);
    if (at + 12 + length > bytes.size()) return "not a whole PNG (truncated in its " + printable(type) + " chunk)";
    if (kept(type)) out += bytes.substr(at, 12 + length);
    if (type == "IEND") return "";
    at += 12 + length;
  }
  return "not a whole PNG (truncated: no IEND chunk)";
}

struct Decoding {
  const std::string* png = nullptr;
  std::size_t at = 0;
  std::string message;  // libpng's first error or warning
};

void on_error(png_structp png, png_const_charp what) {
  auto* d = static_cast<Decoding*>(png_get_error_ptr(png));
  if (d->message.empty()) d->message = what;
  png_longjmp(png, 1);
}

void on_warning(png_structp png, png_const_charp what) {
  auto* d = static_cast<Decoding*>(png_get_error_ptr(png));
  if (d->message.empty()) d->message = what;
}

void on_read(png_structp png, png_bytep out, png_size_t n) {
  auto* d = static_cast<Decoding*>(png_get_io_ptr(png));
  if (d->png->size() - d->at < n) png_error(png, "truncated");
  std::memcpy(out, d->png->data() + d->at, n);
  d->at += n;
}

// Every row of every pass into one row buffer. Only plain C state lives between setjmp and a
// longjmp from libpng: `row` and `d` belong to the caller. "" when libpng had nothing to say.
std::string decode_rows(png_structp png, png_infop info, Decoding& d, std::vector<unsigned char>& row) {
  if (setjmp(png_jmpbuf(png))) return "not a valid PNG (" + printable(d.message, 120) + ")";
  png_set_read_fn(png, &d, on_read);
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_read_info(png, info);
  const std::uint64_t pixels = std::uint64_t{png_get_image_width(png, info)} * png_get_image_height(png, info);
  if (pixels > kMaxImagePixels)
    return "a PNG of " + std::to_string(pixels) + " pixels (at most " + std::to_string(kMaxImagePixels) + ")";
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  row.resize(png_get_rowbytes(png, info));
  for (int pass = 0; pass < passes; ++pass)
    for (png_uint_32 y = 0; y < png_get_image_height(png, info); ++y) png_read_row(png, row.data(), nullptr);
  png_read_end(png, nullptr);
  return d.message.empty() ? "" : "not a valid PNG (" + printable(d.message, 120) + ")";
}

}  // namespace

std::string png_problem(const std::string& png, std::string& stripped) {
  if (const std::string why = stripped_chunks(png, stripped); !why.empty()) return why;
  Decoding d{&stripped};
  png_structp reader = png_create_read_struct(PNG_LIBPNG_VER_STRING, &d, on_error, on_warning);
  png_infop info = reader ? png_create_info_struct(reader) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&reader, nullptr, nullptr);
    return "cannot read as an image: out of memory for libpng";
  }
  std::vector<unsigned char> row;
  const std::string why = decode_rows(reader, info, d, row);
  png_destroy_read_struct(&reader, &info, nullptr);
  return why;
}

}  // namespace vkp
