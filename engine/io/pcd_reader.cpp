#include <vkpeople/io.hpp>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include <lzf.h>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/pcd_header.h"

namespace vkp {

namespace {

// The fields the cloud is filled from; every other field is only stepped over.
struct Roles {
  const PcdField* x = nullptr;
  const PcdField* y = nullptr;
  const PcdField* z = nullptr;
  const PcdField* color = nullptr;  // rgb or rgba, packed 0x(AA)RRGGBB in 32 bits
};

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw io_error(path + ": " + what); }

std::string describe(const PcdField& f) {
  return std::string(1, f.type) + " " + std::to_string(f.size) + " " + std::to_string(f.count);
}

// Looks a field up by name, refusing duplicates: two x fields would leave the choice to chance.
const PcdField* unique_field(const PcdHeader& h, std::string_view name, const std::string& path) {
  const PcdField* found = nullptr;
  for (const PcdField& f : h.fields) {
    if (f.name != name) continue;
    if (found != nullptr) fail(path, "field " + std::string(name) + " appears twice");
    found = &f;
  }
  return found;
}

const PcdField* coordinate(const PcdHeader& h, std::string_view name, const std::string& path) {
  const PcdField* f = unique_field(h, name, path);
  if (f == nullptr) fail(path, "missing field " + std::string(name) + " (need x y z)");
  if (f->type != 'F' || f->size != 4 || f->count != 1)
    fail(path, "field " + std::string(name) + " must be TYPE F SIZE 4 COUNT 1, is " + describe(*f));
  return f;
}

Roles find_roles(const PcdHeader& h, const std::string& path) {
  Roles r{coordinate(h, "x", path), coordinate(h, "y", path), coordinate(h, "z", path)};
  const PcdField* rgb = unique_field(h, "rgb", path);
  const PcdField* rgba = unique_field(h, "rgba", path);
  if (rgb != nullptr && rgba != nullptr) fail(path, "both rgb and rgba fields");
  if (rgb != nullptr && !((rgb->type == 'F' || rgb->type == 'U') && rgb->size == 4 && rgb->count == 1))
    fail(path, "field rgb must be TYPE F or U, SIZE 4, COUNT 1, is " + describe(*rgb));
  if (rgba != nullptr && !(rgba->type == 'U' && rgba->size == 4 && rgba->count == 1))
    fail(path, "field rgba must be TYPE U SIZE 4 COUNT 1, is " + describe(*rgba));
  r.color = rgb != nullptr ? rgb : rgba;
  return r;
}

OrganizedCloud empty_cloud(const PcdHeader& h, const Roles& r, const std::string& path) {
  OrganizedCloud c;
  c.width = static_cast<int>(h.width);  // both <= kPcdMaxPoints
  c.height = static_cast<int>(h.height);
  c.x.resize(h.points);
  c.y.resize(h.points);
  c.z.resize(h.points);
  if (r.color != nullptr) c.rgb.resize(h.points * 3);
  c.source = path;
  return c;
}

void set_color(OrganizedCloud& c, std::uint64_t p, std::uint32_t packed) {
  c.rgb[p * 3 + 0] = static_cast<std::uint8_t>(packed >> 16);
  c.rgb[p * 3 + 1] = static_cast<std::uint8_t>(packed >> 8);
  c.rgb[p * 3 + 2] = static_cast<std::uint8_t>(packed);
}

// Where a field's values lie in decoded binary data. Point-major (DATA binary): records of
// record_bytes. Field-major (binary_compressed): each field's values for all points in one run,
// which starts at points * (the field's record offset).
struct Column {
  const char* base;
  std::uint64_t stride;
};

Column column(const char* data, const PcdHeader& h, const PcdField& f, bool field_major) {
  return field_major ? Column{data + h.points * f.offset, f.bytes()} : Column{data + f.offset, h.record_bytes};
}

template <typename T>
T load(const Column& c, std::uint64_t p) {
  T v;
  std::memcpy(&v, c.base + p * c.stride, sizeof v);
  return v;
}

// data holds exactly h.points * h.record_bytes bytes (checked by the callers).
void decode_binary(const char* data, const PcdHeader& h, const Roles& r, bool field_major, OrganizedCloud& c) {
  const Column x = column(data, h, *r.x, field_major), y = column(data, h, *r.y, field_major),
               z = column(data, h, *r.z, field_major);
  for (std::uint64_t p = 0; p < h.points; ++p) {
    c.x[p] = load<float>(x, p);
    c.y[p] = load<float>(y, p);
    c.z[p] = load<float>(z, p);
  }
  if (r.color == nullptr) return;
  const Column col = column(data, h, *r.color, field_major);
  for (std::uint64_t p = 0; p < h.points; ++p) set_color(c, p, load<std::uint32_t>(col, p));
}

// Each reader checks the data's size before allocating the cloud, so that a short file with
// a huge header cannot make us allocate gigabytes.
OrganizedCloud read_binary(std::string_view data, const PcdHeader& h, const Roles& r, const std::string& path) {
  const std::uint64_t need = h.points * h.record_bytes;  // <= 1e8 * 8e10: fits in 64 bits
  // Trailing bytes are tolerated, as PCL does; missing ones are not.
  if (data.size() < need)
    fail(path, "binary data truncated: expected " + std::to_string(need) + " bytes, found " + std::to_string(data.size()));
  OrganizedCloud c = empty_cloud(h, r, path);
  decode_binary(data.data(), h, r, false, c);
  return c;
}

std::uint32_t load_u32(std::string_view data, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, data.data() + at, sizeof v);
  return v;
}

OrganizedCloud read_compressed(std::string_view data, const PcdHeader& h, const Roles& r, const std::string& path) {
  if (data.size() < 8)
    fail(path, "binary_compressed data truncated: expected 8 size bytes, found " + std::to_string(data.size()));
  const std::uint32_t packed = load_u32(data, 0), unpacked = load_u32(data, 4);
  // PCL pads the file after the compressed block, so only a short block is an error.
  if (packed > data.size() - 8)
    fail(path, "binary_compressed data truncated: expected " + std::to_string(8ull + packed) + " bytes, found " +
                   std::to_string(data.size()));
  const std::uint64_t need = h.points * h.record_bytes;
  if (unpacked != need)
    fail(path, "binary_compressed uncompressed size " + std::to_string(unpacked) + " != " + std::to_string(h.points) +
                   " points * " + std::to_string(h.record_bytes) + " bytes");
  // An LZF back-reference yields at most 264 bytes from 3: a larger claim is corrupt, and
  // refusing it early keeps a tiny file from making us allocate gigabytes.
  if (unpacked > 100ull * packed)
    fail(path, "binary_compressed sizes inconsistent: " + std::to_string(packed) + " bytes cannot expand to " +
                   std::to_string(unpacked));
  std::string out(unpacked, '\0');
  const unsigned got = lzf_decompress(data.data() + 8, packed, out.data(), unpacked);
  if (got != unpacked)
    fail(path, "binary_compressed data corrupt: LZF decompression gave " + std::to_string(got) + " of " +
                   std::to_string(unpacked) + " bytes");
  OrganizedCloud c = empty_cloud(h, r, path);
  decode_binary(out.data(), h, r, true, c);
  return c;
}

// Walks ascii tokens (whitespace-separated; line breaks carry no meaning here).
class AsciiTokens {
 public:
  explicit AsciiTokens(std::string_view text) : text_(text) {}

  bool next(std::string_view& token) {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    if (pos_ == text_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    token = text_.substr(start, pos_ - start);
    return true;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
  std::string_view text_;
  std::size_t pos_ = 0;
};

template <typename T>
bool parse_whole(std::string_view t, T& value) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);  // from_chars takes no '+'
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  return ec == std::errc() && ptr == t.data() + t.size();
}

// Checks one ascii value against its field's type and size; returns its 32 low bits
// (the float's bits for F 4), which is all the roles need.
bool parse_value(std::string_view t, const PcdField& f, std::uint32_t& bits) {
  if (f.type == 'F' && f.size == 4) {
    float v;
    if (!parse_whole(t, v)) return false;
    bits = std::bit_cast<std::uint32_t>(v);
    return true;
  }
  if (f.type == 'F') {
    double v;
    return parse_whole(t, v);
  }
  const int bits_in_field = static_cast<int>(f.size) * 8;
  if (f.type == 'U') {
    std::uint64_t v;
    if (!parse_whole(t, v) || (bits_in_field < 64 && v >> bits_in_field != 0)) return false;
    bits = static_cast<std::uint32_t>(v);
    return true;
  }
  std::int64_t v;
  if (!parse_whole(t, v)) return false;
  const std::int64_t limit = bits_in_field < 64 ? (std::int64_t{1} << (bits_in_field - 1)) : 0;
  return bits_in_field == 64 || (v >= -limit && v < limit);
}

// PCL writes an F-typed rgb in ascii as the integer of its bits (floats would turn some
// colours into NaN); older writers print the float itself, which never looks like an integer.
bool parse_color(std::string_view t, const PcdField& f, std::uint32_t& bits) {
  std::uint32_t packed;
  if (f.type == 'F' && t.find_first_not_of("0123456789") == std::string_view::npos && parse_whole(t, packed)) {
    bits = packed;
    return true;
  }
  return parse_value(t, f, bits);
}

void store_ascii(OrganizedCloud& c, const Roles& r, const PcdField& f, std::uint64_t p, std::uint32_t bits) {
  if (&f == r.x) c.x[p] = std::bit_cast<float>(bits);
  else if (&f == r.y) c.y[p] = std::bit_cast<float>(bits);
  else if (&f == r.z) c.z[p] = std::bit_cast<float>(bits);
  else if (&f == r.color) set_color(c, p, bits);
}

OrganizedCloud read_ascii(std::string_view data, const PcdHeader& h, const Roles& r, const std::string& path) {
  std::uint64_t per_point = 0;
  for (const PcdField& f : h.fields) per_point += f.count;
  // Every value takes at least one character and one separator.
  if (data.size() + 1 < 2 * h.points * per_point)
    fail(path, "ascii data has too few values: " + std::to_string(data.size()) + " bytes cannot hold " +
                   std::to_string(h.points) + " points of " + std::to_string(per_point) + " values");
  OrganizedCloud c = empty_cloud(h, r, path);
  AsciiTokens tokens(data);
  std::string_view t;
  for (std::uint64_t p = 0; p < h.points; ++p) {
    for (const PcdField& f : h.fields) {
      for (std::uint64_t k = 0; k < f.count; ++k) {
        if (!tokens.next(t))
          fail(path, "ascii data has too few values: ends in point " + std::to_string(p) + " of " +
                         std::to_string(h.points));
        std::uint32_t bits = 0;
        const bool ok = &f == r.color ? parse_color(t, f, bits) : parse_value(t, f, bits);
        if (!ok)
          fail(path, "ascii data: bad " + describe(f) + " value '" + printable(t) + "' for field " +
                         printable(f.name) + " of point " + std::to_string(p));
        store_ascii(c, r, f, p, bits);
      }
    }
  }
  if (tokens.next(t)) fail(path, "ascii data has too many values: more than " + std::to_string(h.points) + " points");
  return c;
}

}  // namespace

OrganizedCloud parse_pcd(std::string_view bytes, const std::string& path) {
  const PcdHeader h = parse_pcd_header(bytes, path);
  const Roles roles = find_roles(h, path);
  const std::string_view data = bytes.substr(h.data_offset);
  switch (h.data) {
    case PcdData::Ascii: return read_ascii(data, h, roles, path);
    case PcdData::Binary: return read_binary(data, h, roles, path);
    case PcdData::BinaryCompressed: return read_compressed(data, h, roles, path);
  }
  fail(path, "unknown PCD data encoding");
}

OrganizedCloud read_pcd(const std::string& path) { return parse_pcd(read_file_bytes(path), path); }

DepthFrame depth_from_cloud(const OrganizedCloud& cloud) {
  DepthFrame f;
  f.width = cloud.width;
  f.height = cloud.height;
  f.depth_m.resize(cloud.z.size());
  for (std::size_t i = 0; i < cloud.z.size(); ++i) {
    // Infinities are no more a reading than NaN is.
    const bool valid =
        std::isfinite(cloud.x[i]) && std::isfinite(cloud.y[i]) && std::isfinite(cloud.z[i]) && cloud.z[i] > 0;
    f.depth_m[i] = valid ? cloud.z[i] : std::numeric_limits<float>::quiet_NaN();
  }
  f.rgb = cloud.rgb;
  f.source = cloud.source;
  return f;
}

}  // namespace vkp
