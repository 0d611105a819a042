#include <vkpeople/io.hpp>

#include <charconv>
#include <cstring>
#include <limits>

#include <lzf.h>

#include "engine/core/error.h"
#include "engine/io/file_io.h"

namespace vkp {

namespace {

std::size_t checked_points(const OrganizedCloud& c, const std::string& path) {
  require_io(c.width > 0 && c.height > 0, path + ": cannot write a " + std::to_string(c.width) + "x" +
                                           std::to_string(c.height) + " cloud");
  const std::size_t n = static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height);
  require_io(c.x.size() == n && c.y.size() == n && c.z.size() == n,
          path + ": cloud x/y/z sizes do not match " + std::to_string(c.width) + "x" + std::to_string(c.height));
  require_io(c.rgb.empty() || c.rgb.size() == 3 * n, path + ": cloud rgb size does not match its points");
  return n;
}

std::string header(const OrganizedCloud& c, std::size_t n, const char* data) {
  const bool rgb = !c.rgb.empty();
  std::string h = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";
  h += rgb ? "FIELDS x y z rgba\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
           : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  h += "WIDTH " + std::to_string(c.width) + "\nHEIGHT " + std::to_string(c.height) + "\n";
  h += "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) + "\nDATA " + data + "\n";
  return h;
}

// Opaque alpha: readers that honour rgba must not see the colours as transparent.
std::uint32_t packed_rgba(const OrganizedCloud& c, std::size_t p) {
  return 0xFF000000u | std::uint32_t{c.rgb[3 * p]} << 16 | std::uint32_t{c.rgb[3 * p + 1]} << 8 | c.rgb[3 * p + 2];
}

template <typename T>
void append(std::string& out, T v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  out.append(b, sizeof v);
}

// Shortest text that reads back to the same float (std::to_chars guarantees the round trip).
void append_text(std::string& out, float v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  out.append(b, r.ptr);
}

std::string ascii_data(const OrganizedCloud& c, std::size_t n) {
  std::string out;
  out.reserve(n * 40);
  for (std::size_t p = 0; p < n; ++p) {
    append_text(out, c.x[p]);
    out += ' ';
    append_text(out, c.y[p]);
    out += ' ';
    append_text(out, c.z[p]);
    if (!c.rgb.empty()) out += ' ' + std::to_string(packed_rgba(c, p));
    out += '\n';
  }
  return out;
}

std::string binary_data(const OrganizedCloud& c, std::size_t n) {
  std::string out;
  out.reserve(n * 16);
  for (std::size_t p = 0; p < n; ++p) {
    append(out, c.x[p]);
    append(out, c.y[p]);
    append(out, c.z[p]);
    if (!c.rgb.empty()) append(out, packed_rgba(c, p));
  }
  return out;
}

// binary_compressed stores fields one after another (all x, then all y, ...): runs of like
// values compress far better than interleaved records.
std::string field_major_data(const OrganizedCloud& c, std::size_t n) {
  std::string out;
  out.reserve(n * 16);
  for (const auto* v : {&c.x, &c.y, &c.z})
    for (float f : *v) append(out, f);
  if (!c.rgb.empty())
    for (std::size_t p = 0; p < n; ++p) append(out, packed_rgba(c, p));
  return out;
}

std::string compressed_data(const OrganizedCloud& c, std::size_t n, const std::string& path) {
  const std::string raw = field_major_data(c, n);
  require_io(raw.size() < std::numeric_limits<std::uint32_t>::max() / 2,
          path + ": cloud too large for binary_compressed (sizes are 32-bit)");
  // LZF's worst case grows incompressible data by about 1/32; leave room for it.
  std::string packed(raw.size() + raw.size() / 16 + 64, '\0');
  const unsigned size = lzf_compress(raw.data(), static_cast<unsigned>(raw.size()), packed.data(),
                                     static_cast<unsigned>(packed.size()));
  require_io(size > 0, path + ": LZF compression failed");
  std::string out;
  append(out, static_cast<std::uint32_t>(size));
  append(out, static_cast<std::uint32_t>(raw.size()));
  out.append(packed.data(), size);
  return out;
}

std::string encode(const OrganizedCloud& c, PcdEncoding e, const std::string& path) {
  const std::size_t n = checked_points(c, path);
  switch (e) {
    case PcdEncoding::Ascii: return header(c, n, "ascii") + ascii_data(c, n);
    case PcdEncoding::Binary: return header(c, n, "binary") + binary_data(c, n);
    case PcdEncoding::BinaryCompressed: return header(c, n, "binary_compressed") + compressed_data(c, n, path);
  }
  throw io_error(path + ": unknown PCD encoding");
}

}  // namespace

void write_pcd(const std::string& path, const OrganizedCloud& cloud, PcdEncoding encoding) {
  const std::string bytes = encode(cloud, encoding, path);
  write_file_atomically(path, bytes);
}

}  // namespace vkp
