// What an image file must be before OpenCV's decoders see it. Those decoders print on stderr
// (libpng and libjpeg report damage there themselves), allocate the pixels a header claims before
// reading any, and come in dozens of formats the project never reads. So only PNG, JPEG and PNM
// (PGM, PPM, PBM) pass, each checked first: a PNG and a JPEG are decoded once by their own library
// with handlers that print nothing (any error or warning refuses the file), a PNM's header is
// held against its data, and every image's pixel count is bounded.
#pragma once
#include <cstdint>
#include <string>

namespace vkp {

// Beyond any sensor (a 64-megapixel image); keeps a few-byte header from claiming gigabytes.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 26;

// The bytes OpenCV may decode: a PNG without its ancillary chunks (colour profiles, text,
// gamma: none changes the pixels OpenCV gives, and each can make libpng warn), any other image
// as it is. Throws Error "path: ..." naming what is wrong.
std::string checked_image_bytes(const std::string& bytes, const std::string& path);

// The checks of each format, "" when the image passes, else why not. png and jpeg: the whole file.
std::string png_problem(const std::string& png, std::string& stripped);
std::string jpeg_problem(const std::string& jpeg);
std::string pnm_problem(const std::string& pnm);

}  // namespace vkp
