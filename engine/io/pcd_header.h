// The text header of a PCD file (v0.5-v0.7 keys), parsed and checked for consistency so that
// the data decoders can trust every size and offset in it.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/io/printable_text.h"

namespace vkp {

enum class PcdData { Ascii, Binary, BinaryCompressed };

struct PcdField {
  std::string name;
  char type = 'F';           // 'I' signed, 'U' unsigned, 'F' floating point
  std::uint32_t size = 4;    // bytes per value: 1, 2, 4 or 8
  std::uint64_t count = 1;   // values per point
  std::uint64_t offset = 0;  // bytes before this field in a point-major record

  std::uint64_t bytes() const { return size * count; }
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 0;
  std::uint64_t points = 0;        // width * height, checked against POINTS
  std::uint64_t record_bytes = 0;  // sum of the fields' bytes
  PcdData data = PcdData::Binary;
  std::size_t data_offset = 0;     // first byte after the DATA line
};

// Caps that keep all size arithmetic far from overflow and reject absurd headers early.
inline constexpr std::uint64_t kPcdMaxPoints = 100'000'000;
inline constexpr std::uint64_t kPcdMaxFields = 10'000;
inline constexpr std::uint64_t kPcdMaxCount = 1'000'000;

// Parses the header at the start of bytes. Requires an organized cloud (HEIGHT > 1) and
// POINTS == WIDTH*HEIGHT. Throws Error "path: ..." on anything missing or malformed.
PcdHeader parse_pcd_header(std::string_view bytes, const std::string& path);

}  // namespace vkp
