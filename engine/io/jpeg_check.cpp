// JPEG files before OpenCV decodes them: decoded once by libjpeg with an error manager that
// records its errors and warnings ("Corrupt JPEG data: ...") instead of printing them, so that
// OpenCV's own libjpeg pass over the same bytes has nothing to say.
#include <csetjmp>
#include <cstdio>  // jpeglib.h needs FILE
#include <string>
#include <vector>

#include <jpeglib.h>

#include "engine/io/image_check.h"
#include "engine/io/printable_text.h"

namespace vkp {

namespace {

struct Errors {
  jpeg_error_mgr manager;  // first: libjpeg hands back a pointer to it
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
};

void on_error(j_common_ptr info) {
  auto* e = reinterpret_cast<Errors*>(info->err);
  if (e->message[0] == '\0') e->manager.format_message(info, e->message);
  std::longjmp(e->jump, 1);
}

// Level -1 is a warning (corrupt data libjpeg decodes past); higher levels are trace messages.
void on_message(j_common_ptr info, int level) {
  auto* e = reinterpret_cast<Errors*>(info->err);
  if (level < 0 && e->message[0] == '\0') e->manager.format_message(info, e->message);
}

void silent(j_common_ptr) {}

// Every scanline into one row buffer; only plain C state lives between setjmp and libjpeg's
// longjmp (`row` belongs to the caller).
std::string decode_rows(jpeg_decompress_struct& info, Errors& errors, const std::string& jpeg,
                        std::vector<unsigned char>& row) {
  if (setjmp(errors.jump)) return "not a valid JPEG (" + printable(errors.message, 120) + ")";
  jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(jpeg.data()), static_cast<unsigned long>(jpeg.size()));
  jpeg_read_header(&info, TRUE);
  const unsigned long long pixels = static_cast<unsigned long long>(info.image_width) * info.image_height;
  if (pixels > kMaxImagePixels)
    return "a JPEG of " + std::to_string(pixels) + " pixels (at most " + std::to_string(kMaxImagePixels) + ")";
  jpeg_start_decompress(&info);
  row.resize(static_cast<std::size_t>(info.output_width) * info.output_components);
  JSAMPROW rows[1] = {row.data()};
  while (info.output_scanline < info.output_height) jpeg_read_scanlines(&info, rows, 1);
  jpeg_finish_decompress(&info);
  return errors.message[0] == '\0' ? "" : "not a valid JPEG (" + printable(errors.message, 120) + ")";
}

}  // namespace

std::string jpeg_problem(const std::string& jpeg) {
  jpeg_decompress_struct info;
  Errors errors;
  info.err = jpeg_std_error(&errors.manager);
  errors.manager.error_exit = on_error;
  errors.manager.emit_message = on_message;
  errors.manager.output_message = silent;
  jpeg_create_decompress(&info);
  std::vector<unsigned char> row;
  const std::string why = decode_rows(info, errors, jpeg, row);
  jpeg_destroy_decompress(&info);
  return why;
}

}  // namespace vkp
