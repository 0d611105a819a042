// The PCD reader and writer: round trips of all three encodings, fields it must step over,
// ascii parsing, and every malformed or truncated file it must refuse with a one-line Error.
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <lzf.h>

#include "engine/core/error.h"
#include <vkpeople/io.hpp>
#include "tests/synthetic_cloud.h"
#include "tests/test_support.h"

namespace vkp {
namespace {

namespace fs = std::filesystem;
using test::read_bytes;
using test::write_bytes;

// Bit patterns, so that NaN positions and -0 count, not just values.
void expect_same_bits(const std::vector<float>& a, const std::vector<float>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint32_t>(a[i]), std::bit_cast<std::uint32_t>(b[i])) << what << "[" << i << "]";
}

void expect_same_cloud(const OrganizedCloud& a, const OrganizedCloud& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  expect_same_bits(a.x, b.x, "x");
  expect_same_bits(a.y, b.y, "y");
  expect_same_bits(a.z, b.z, "z");
  EXPECT_EQ(a.rgb, b.rgb);
}

// Reading path must throw a one-line vkp::Error that names the file (and contains `part`).
void expect_read_error(const fs::path& path, const std::string& part = "") {
  test::expect_file_error([&] { read_pcd(path.string()); }, path, part);
}

std::string header(const std::string& fields, const std::string& size, const std::string& type,
                   const std::string& count, int w, int h, const std::string& data) {
  return "# test\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\nCOUNT " + count +
         "\nWIDTH " + std::to_string(w) + "\nHEIGHT " + std::to_string(h) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(w * h) + "\nDATA " + data + "\n";
}

std::string xyz_header(int w, int h, const std::string& data) { return header("x y z", "4 4 4", "F F F", "1 1 1", w, h, data); }

template <typename T>
void put(std::string& s, T v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  s.append(b, sizeof v);
}

std::string lzf_block(const std::string& raw) {
  std::string out(raw.size() * 2 + 64, '\0');
  const unsigned n = lzf_compress(raw.data(), static_cast<unsigned>(raw.size()), out.data(), static_cast<unsigned>(out.size()));
  std::string block;
  put(block, static_cast<std::uint32_t>(n));
  put(block, static_cast<std::uint32_t>(raw.size()));
  return block + out.substr(0, n);
}

struct EncodingCase {
  PcdEncoding encoding;
  bool rgb;
};

class PcdRoundTrip : public ::testing::TestWithParam<EncodingCase> {};

TEST_P(PcdRoundTrip, WriterThenReaderGivesTheSameBits) {
  const auto dir = test::temp_dir("pcd_round_trip");
  OrganizedCloud cloud = test::synthetic_cloud(test::small_camera(), GetParam().rgb);
  // Values whose text form is easy to get wrong.
  cloud.x[0] = -0.0f;
  cloud.y[0] = std::numeric_limits<float>::denorm_min();
  cloud.z[0] = std::numeric_limits<float>::max();
  cloud.x[1] = 0.1f;
  cloud.z[1] = std::numeric_limits<float>::infinity();
  const fs::path path = dir / "cloud.pcd";
  write_pcd(path.string(), cloud, GetParam().encoding);
  const OrganizedCloud back = read_pcd(path.string());
  expect_same_cloud(cloud, back);
  EXPECT_EQ(back.source, path.string());
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  const std::string text = read_bytes(path);
  EXPECT_NE(text.find(GetParam().rgb ? "FIELDS x y z rgba\n" : "FIELDS x y z\n"), std::string::npos);
}

std::string encoding_case_name(const ::testing::TestParamInfo<EncodingCase>& info) {
  static const char* const names[] = {"Ascii", "Binary", "BinaryCompressed"};
  return std::string(names[static_cast<int>(info.param.encoding)]) + (info.param.rgb ? "Rgb" : "NoRgb");
}

INSTANTIATE_TEST_SUITE_P(PcdReader, PcdRoundTrip,
                         ::testing::Values(EncodingCase{PcdEncoding::Ascii, true}, EncodingCase{PcdEncoding::Ascii, false},
                                           EncodingCase{PcdEncoding::Binary, true}, EncodingCase{PcdEncoding::Binary, false},
                                           EncodingCase{PcdEncoding::BinaryCompressed, true},
                                           EncodingCase{PcdEncoding::BinaryCompressed, false}),
                         encoding_case_name);

// A layout with fields of every type, size and count around the ones the reader keeps:
// a (U1 x3), x, _ (I2 padding), y, normal (F8 x3), z, rgb (F4), c (I8 x2).
constexpr int kW = 3, kH = 2;
const std::string kFields = "a x _ y normal z rgb c";
const std::string kSizes = "1 4 2 4 8 4 4 8";
const std::string kTypes = "U F I F F F F I";
const std::string kCounts = "3 1 1 1 3 1 1 2";

float px(int p) { return 0.5f * p - 1.0f; }
float py(int p) { return 0.25f * p; }
float pz(int p) { return 1.0f + p; }
std::uint32_t pcolor(int p) { return 0x00102030u + static_cast<std::uint32_t>(p) * 0x00010101u; }

std::string point_major() {
  std::string d;
  for (int p = 0; p < kW * kH; ++p) {
    for (int k = 0; k < 3; ++k) put<std::uint8_t>(d, static_cast<std::uint8_t>(200 + k));
    put(d, px(p));
    put<std::int16_t>(d, -7);
    put(d, py(p));
    for (int k = 0; k < 3; ++k) put(d, 1e300 * k);
    put(d, pz(p));
    put(d, std::bit_cast<float>(pcolor(p)));
    for (int k = 0; k < 2; ++k) put<std::int64_t>(d, -(std::int64_t{1} << 60));
  }
  return d;
}

std::string field_major() {
  std::string d;
  const int n = kW * kH;
  for (int p = 0; p < n; ++p)
    for (int k = 0; k < 3; ++k) put<std::uint8_t>(d, static_cast<std::uint8_t>(200 + k));
  for (int p = 0; p < n; ++p) put(d, px(p));
  for (int p = 0; p < n; ++p) put<std::int16_t>(d, -7);
  for (int p = 0; p < n; ++p) put(d, py(p));
  for (int p = 0; p < n; ++p)
    for (int k = 0; k < 3; ++k) put(d, 1e300 * k);
  for (int p = 0; p < n; ++p) put(d, pz(p));
  for (int p = 0; p < n; ++p) put(d, std::bit_cast<float>(pcolor(p)));
  for (int p = 0; p < n; ++p)
    for (int k = 0; k < 2; ++k) put<std::int64_t>(d, -(std::int64_t{1} << 60));
  return d;
}

std::string ascii_rows() {
  std::string d;
  for (int p = 0; p < kW * kH; ++p) {
    d += "200 201 202 " + std::to_string(px(p)) + " -7 " + std::to_string(py(p)) + " 0 1e300 2e300 " +
         std::to_string(pz(p)) + " " + std::to_string(pcolor(p)) + " -1152921504606846976 -1152921504606846976\n";
  }
  return d;
}

void expect_mixed_fields_read(const fs::path& path) {
  const OrganizedCloud c = read_pcd(path.string());
  ASSERT_EQ(c.width, kW);
  ASSERT_EQ(c.height, kH);
  ASSERT_EQ(c.rgb.size(), 3u * kW * kH);
  for (int p = 0; p < kW * kH; ++p) {
    EXPECT_EQ(c.x[p], px(p)) << p;
    EXPECT_EQ(c.y[p], py(p)) << p;
    EXPECT_EQ(c.z[p], pz(p)) << p;
    const std::uint32_t col = pcolor(p);
    EXPECT_EQ(c.rgb[3 * p], (col >> 16) & 0xFF);
    EXPECT_EQ(c.rgb[3 * p + 1], (col >> 8) & 0xFF);
    EXPECT_EQ(c.rgb[3 * p + 2], col & 0xFF);
  }
}

TEST(PcdReader, SkipsOtherFieldsInBinary) {
  const auto path = test::temp_dir("pcd_skip") / "mixed.pcd";
  write_bytes(path, header(kFields, kSizes, kTypes, kCounts, kW, kH, "binary") + point_major());
  expect_mixed_fields_read(path);
}

TEST(PcdReader, SkipsOtherFieldsInBinaryCompressed) {
  const auto path = test::temp_dir("pcd_skip") / "mixed.pcd";
  write_bytes(path, header(kFields, kSizes, kTypes, kCounts, kW, kH, "binary_compressed") + lzf_block(field_major()));
  expect_mixed_fields_read(path);
}

TEST(PcdReader, SkipsOtherFieldsInAscii) {
  const auto path = test::temp_dir("pcd_skip") / "mixed.pcd";
  // rgb is F-typed but written as the integer of its bits, as PCL does.
  write_bytes(path, header(kFields, kSizes, kTypes, kCounts, kW, kH, "ascii") + ascii_rows());
  expect_mixed_fields_read(path);
}

TEST(PcdReader, ToleratesPaddingAfterBinaryData) {
  // PCL leaves slack after the compressed block; the real five_people.pcd has some.
  const auto path = test::temp_dir("pcd_pad") / "padded.pcd";
  write_bytes(path, header(kFields, kSizes, kTypes, kCounts, kW, kH, "binary_compressed") + lzf_block(field_major()) +
                        std::string(100, '\0'));
  expect_mixed_fields_read(path);
}

TEST(PcdReader, ParsesAsciiForms) {
  const auto path = test::temp_dir("pcd_ascii") / "forms.pcd";
  // v0.6-style header (no VERSION, COUNT, VIEWPOINT or POINTS), comments, blank lines, CRLF,
  // nan, signs and exponents; rgb as an F-typed float printed by an old writer.
  const float color_as_float = std::bit_cast<float>(0x00FF8001u);
  char color_text[64];
  std::snprintf(color_text, sizeof color_text, "%.9g", color_as_float);
  const std::string text = "# old style\r\nFIELDS x y z rgb\r\nSIZE 4 4 4 4\r\nTYPE F F F F\r\n\r\nWIDTH 2\r\nHEIGHT 2\r\n"
                           "# comment before data\nDATA ascii\r\n"
                           "1.5 -2 3e-1 " + std::string(color_text) + "\r\n"
                           "nan nan nan 0\n"
                           "+0.25\t-1E2   4 16711680\n"
                           "-0 NaN 7 255\n";
  write_bytes(path, text);
  const OrganizedCloud c = read_pcd(path.string());
  ASSERT_EQ(c.width, 2);
  ASSERT_EQ(c.height, 2);
  EXPECT_EQ(c.x[0], 1.5f);
  EXPECT_EQ(c.y[0], -2.0f);
  EXPECT_EQ(c.z[0], 0.3f);
  EXPECT_EQ((std::vector<std::uint8_t>{c.rgb[0], c.rgb[1], c.rgb[2]}), (std::vector<std::uint8_t>{0xFF, 0x80, 0x01}));
  EXPECT_TRUE(std::isnan(c.x[1]) && std::isnan(c.y[1]) && std::isnan(c.z[1]));
  EXPECT_EQ(c.x[2], 0.25f);
  EXPECT_EQ(c.y[2], -100.0f);
  EXPECT_EQ((std::vector<std::uint8_t>{c.rgb[6], c.rgb[7], c.rgb[8]}), (std::vector<std::uint8_t>{0xFF, 0, 0}));
  EXPECT_TRUE(std::signbit(c.x[3]));
  EXPECT_TRUE(std::isnan(c.y[3]));
  EXPECT_EQ(c.rgb[11], 255);
}

TEST(PcdReader, RefusesMalformedHeaders) {
  const auto dir = test::temp_dir("pcd_bad_header");
  const std::string data = std::string(4 * 12, '\0');
  struct Case {
    const char* name;
    std::string text;
    const char* part;
  };
  const std::vector<Case> cases = {
      {"empty", "", "empty file"},
      {"only_comment", "# .PCD v0.7\n", "no DATA line"},
      {"no_data_line", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\n", "no DATA line"},
      {"binary_garbage", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), "unknown key"},
      {"unknown_key", "COLOUR red\n" + xyz_header(2, 2, "binary"), "unknown key 'COLOUR'"},
      {"twice", "WIDTH 2\n" + xyz_header(2, 2, "binary"), "WIDTH given twice"},
      {"no_fields", "SIZE 4\nTYPE F\nWIDTH 2\nHEIGHT 2\nDATA binary\n", "no FIELDS"},
      {"size_count", header("x y z", "4 4", "F F F", "1 1 1", 2, 2, "binary"), "SIZE has 2 values for 3 FIELDS"},
      {"type_count", header("x y z", "4 4 4", "F F F F", "1 1 1", 2, 2, "binary"), "TYPE has 4"},
      {"count_count", header("x y z", "4 4 4", "F F F", "1", 2, 2, "binary"), "COUNT has 1"},
      {"x_unsigned", header("x y z", "4 4 4", "U F F", "1 1 1", 2, 2, "binary"), "field x must be TYPE F SIZE 4"},
      {"y_double", header("x y z", "4 8 4", "F F F", "1 1 1", 2, 2, "binary"), "field y must be"},
      {"z_count", header("x y z", "4 4 4", "F F F", "1 1 2", 2, 2, "binary"), "field z must be"},
      {"missing_z", header("x y", "4 4", "F F", "1 1", 2, 2, "binary"), "missing field z"},
      {"twice_x", header("x y z x", "4 4 4 4", "F F F F", "1 1 1 1", 2, 2, "binary"), "field x appears twice"},
      {"rgba_float", header("x y z rgba", "4 4 4 4", "F F F F", "1 1 1 1", 2, 2, "binary"), "field rgba must be"},
      {"rgb_short", header("x y z rgb", "4 4 4 2", "F F F U", "1 1 1 1", 2, 2, "binary"), "field rgb must be"},
      {"rgb_and_rgba", header("x y z rgb rgba", "4 4 4 4 4", "F F F U U", "1 1 1 1 1", 2, 2, "binary"), "both"},
      {"bad_type", header("x y z q", "4 4 4 4", "F F F X", "1 1 1 1", 2, 2, "binary"), "TYPE 'X'"},
      {"bad_size", header("x y z q", "4 4 4 3", "F F F U", "1 1 1 1", 2, 2, "binary"), "SIZE 3"},
      {"float_size_2", header("x y z q", "4 4 4 2", "F F F F", "1 1 1 1", 2, 2, "binary"), "TYPE F with SIZE 2"},
      {"count_zero", header("x y z q", "4 4 4 4", "F F F U", "1 1 1 0", 2, 2, "binary"), "COUNT 0"},
      {"count_huge", header("x y z q", "4 4 4 4", "F F F U", "1 1 1 99999999999", 2, 2, "binary"), "COUNT value"},
      {"unorganized", xyz_header(4, 1, "binary"), "not an organized cloud"},
      {"width_zero", xyz_header(0, 2, "binary"), "positive"},
      {"points_wrong", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 5\nDATA binary\n",
       "POINTS 5 != WIDTH*HEIGHT 4"},
      {"width_text", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH abc\nHEIGHT 2\nDATA binary\n", "WIDTH value 'abc'"},
      {"width_negative", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH -5\nHEIGHT 2\nDATA binary\n", "WIDTH value"},
      {"width_two_values", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2 3\nHEIGHT 2\nDATA binary\n", "needs one value"},
      {"absurd_size", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 100000\nHEIGHT 100000\nDATA binary\n", "over"},
      {"overflow", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4294967296\nHEIGHT 4294967296\nDATA binary\n",
       "WIDTH value"},
      {"huge_number", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 99999999999999999999999\nHEIGHT 2\nDATA binary\n",
       "WIDTH value"},
      {"bad_data", xyz_header(2, 2, "binary_lzma"), "DATA 'binary_lzma'"},
      {"data_no_value", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nDATA\n", "DATA has no value"},
      {"bad_version", "VERSION 2.0\n" + xyz_header(2, 2, "binary").substr(19), "VERSION '2.0'"},
      {"bad_viewpoint", "VIEWPOINT 0 0 0\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nDATA binary\n",
       "VIEWPOINT needs 7"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path path = dir / (std::string(c.name) + ".pcd");
    // Binary data after a header, so that only the header can be at fault.
    write_bytes(path, c.text.find("DATA") == std::string::npos ? c.text : c.text + data);
    expect_read_error(path, c.part);
  }
}

TEST(PcdReader, RefusesBadBinaryData) {
  const auto dir = test::temp_dir("pcd_bad_data");
  const std::string raw(4 * 12, '\x01');
  const std::string good = lzf_block(raw);
  std::string wrong_unpacked = good;
  const std::uint32_t bad = 4 * 12 + 4;
  std::memcpy(wrong_unpacked.data() + 4, &bad, 4);
  std::string too_big = good;
  const std::uint32_t huge = 0xFFFFFFF0u;
  std::memcpy(too_big.data(), &huge, 4);
  std::string corrupt = good.substr(0, 8);
  corrupt += std::string(good.size() - 8, '\xFF');  // back-references before the start
  std::string absurd;
  put<std::uint32_t>(absurd, 2);
  put<std::uint32_t>(absurd, 4u * 1000 * 1000 * 12);
  absurd += std::string(2, '\0');
  struct Case {
    const char* name;
    std::string text;
    const char* part;
  };
  const std::vector<Case> cases = {
      {"binary_short", xyz_header(2, 2, "binary") + raw.substr(0, 47), "binary data truncated: expected 48 bytes, found 47"},
      {"binary_none", xyz_header(2, 2, "binary"), "binary data truncated"},
      {"compressed_no_sizes", xyz_header(2, 2, "binary_compressed") + "\x05", "expected 8 size bytes, found 1"},
      {"compressed_short", xyz_header(2, 2, "binary_compressed") + good.substr(0, good.size() - 1),
       "binary_compressed data truncated"},
      {"compressed_claims_4gb", xyz_header(2, 2, "binary_compressed") + too_big, "binary_compressed data truncated"},
      {"unpacked_size_wrong", xyz_header(2, 2, "binary_compressed") + wrong_unpacked, "uncompressed size 52 != 4 points"},
      {"lzf_corrupt", xyz_header(2, 2, "binary_compressed") + corrupt, "LZF decompression"},
      {"ratio_absurd", xyz_header(2000, 2000, "binary_compressed") + absurd, "cannot expand"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path path = dir / (std::string(c.name) + ".pcd");
    write_bytes(path, c.text);
    expect_read_error(path, c.part);
  }
}

TEST(PcdReader, RefusesBadAsciiData) {
  const auto dir = test::temp_dir("pcd_bad_ascii");
  const std::string mixed = header("x y z u i", "4 4 4 1 1", "F F F U I", "1 1 1 1 1", 2, 2, "ascii");
  struct Case {
    const char* name;
    std::string text;
    const char* part;
  };
  const std::vector<Case> cases = {
      {"empty_data", xyz_header(2, 2, "ascii"), "too few values"},
      {"too_few", xyz_header(2, 2, "ascii") + "1 2 3\n4 5 6\n7 8 9\n10 11\n", "too few values"},
      {"too_many", xyz_header(2, 2, "ascii") + "1 2 3\n4 5 6\n7 8 9\n10 11 12\n13\n", "too many values"},
      {"letters", xyz_header(2, 2, "ascii") + "1 2 3\n4 abc 6\n7 8 9\n10 11 12\n", "bad F 4 1 value 'abc' for field y of point 1"},
      {"two_dots", xyz_header(2, 2, "ascii") + "1 2 3\n4 5 6\n7 8 1.2.3\n10 11 12\n", "'1.2.3'"},
      {"float_overflow", xyz_header(2, 2, "ascii") + "1 2 3\n4 5 6\n7 8 1e99\n10 11 12\n", "'1e99'"},
      {"unsigned_negative", mixed + "1 2 3 -1 0\n1 2 3 0 0\n1 2 3 0 0\n1 2 3 0 0\n", "field u"},
      {"u8_too_big", mixed + "1 2 3 256 0\n1 2 3 0 0\n1 2 3 0 0\n1 2 3 0 0\n", "'256'"},
      {"i8_too_big", mixed + "1 2 3 0 128\n1 2 3 0 0\n1 2 3 0 0\n1 2 3 0 0\n", "'128'"},
      {"i8_float", mixed + "1 2 3 0 1.5\n1 2 3 0 0\n1 2 3 0 0\n1 2 3 0 0\n", "'1.5'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path path = dir / (std::string(c.name) + ".pcd");
    write_bytes(path, c.text);
    expect_read_error(path, c.part);
  }
  // The limits themselves are fine.
  const fs::path ok = dir / "limits.pcd";
  write_bytes(ok, mixed + "1 2 3 255 -128\n1 2 3 0 127\n1 2 3 0 0\n1 2 3 0 0\n");
  EXPECT_NO_THROW(read_pcd(ok.string()));
}

// Cuts a generated file at every offset through the header and the first data bytes, and at
// many points through the data: each prefix must be refused cleanly (run under ASan too).
void expect_every_prefix_refused(PcdEncoding encoding, std::size_t data_step) {
  const auto dir = test::temp_dir("pcd_truncated");
  const fs::path full = dir / "full.pcd";
  write_pcd(full.string(), test::synthetic_cloud(test::small_camera(), true), encoding);
  const std::string bytes = read_bytes(full);
  const std::size_t header_end = bytes.find("DATA ");
  ASSERT_NE(header_end, std::string::npos);
  const std::size_t data_start = bytes.find('\n', header_end) + 1;
  std::vector<std::size_t> cuts;
  for (std::size_t n = 0; n < data_start + 16; ++n) cuts.push_back(n);
  for (std::size_t n = data_start + 16; n < bytes.size(); n += data_step) cuts.push_back(n);
  cuts.push_back(bytes.size() - 1);
  for (std::size_t n : cuts) {
    SCOPED_TRACE("cut to " + std::to_string(n) + " of " + std::to_string(bytes.size()) + " bytes");
    const fs::path cut = dir / "five_people_cut.pcd";
    write_bytes(cut, bytes.substr(0, n));
    expect_read_error(cut);
  }
}

TEST(PcdReader, RefusesEveryTruncationOfBinaryCompressed) {
  expect_every_prefix_refused(PcdEncoding::BinaryCompressed, 97);
}

TEST(PcdReader, RefusesEveryTruncationOfBinary) { expect_every_prefix_refused(PcdEncoding::Binary, 97); }

TEST(PcdReader, RefusesTruncatedAscii) {
  // In ascii a cut inside the last number still leaves a number, so cut whole lines off.
  const auto dir = test::temp_dir("pcd_truncated_ascii");
  const fs::path full = dir / "full.pcd";
  write_pcd(full.string(), test::synthetic_cloud(test::small_camera(), true), PcdEncoding::Ascii);
  const std::string bytes = read_bytes(full);
  const std::size_t data_start = bytes.find('\n', bytes.find("DATA ")) + 1;
  for (std::size_t n : {std::size_t{0}, std::size_t{10}, data_start - 3, data_start, data_start + 1,
                        (data_start + bytes.size()) / 2, bytes.rfind('\n', bytes.size() - 2) + 1}) {
    SCOPED_TRACE("cut to " + std::to_string(n));
    const fs::path cut = dir / "cut.pcd";
    write_bytes(cut, bytes.substr(0, n));
    expect_read_error(cut);
  }
}

// Random byte corruption anywhere (header digits, sizes, LZF stream): the reader may accept
// the result or refuse it with an Error, but nothing else (run under ASan/UBSan too).
TEST(PcdReader, SurvivesCorruptedBytes) {
  const auto dir = test::temp_dir("pcd_corrupt");
  std::mt19937 rng(12345);
  for (PcdEncoding e : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    const fs::path full = dir / "full.pcd";
    write_pcd(full.string(), test::synthetic_cloud(Intrinsics{10, 10, 4, 3, 8, 6}, true), e);
    const std::string bytes = read_bytes(full);
    const std::size_t header_size = bytes.find('\n', bytes.find("DATA ")) + 1;
    for (int trial = 0; trial < 300; ++trial) {
      std::string bad = bytes;
      // Half the trials hit the header or the first data bytes, where sizes live.
      const std::size_t span = trial % 2 ? bad.size() : std::min(bad.size(), header_size + 8);
      for (int k = 0; k < 1 + trial % 4; ++k) bad[rng() % span] = static_cast<char>(rng());
      const fs::path path = dir / "corrupt.pcd";
      write_bytes(path, bad);
      try {
        read_pcd(path.string());
      } catch (const Error& err) {
        EXPECT_NE(std::string(err.what()).find("corrupt.pcd"), std::string::npos) << err.what();
      }
    }
  }
}

TEST(PcdReader, RefusesMissingFileAndDirectory) {
  const auto dir = test::temp_dir("pcd_missing");
  expect_read_error(dir / "absent.pcd", "no such file");
  fs::create_directory(dir / "folder.pcd");
  expect_read_error(dir / "folder.pcd", "not a regular file");
}

TEST(PcdReader, WriterRefusesInconsistentCloudAndLeavesNoFile) {
  const auto dir = test::temp_dir("pcd_writer_bad");
  OrganizedCloud c = test::synthetic_cloud(test::small_camera(), true);
  c.rgb.pop_back();
  EXPECT_THROW(write_pcd((dir / "bad.pcd").string(), c, PcdEncoding::Binary), Error);
  EXPECT_FALSE(fs::exists(dir / "bad.pcd"));
  EXPECT_FALSE(fs::exists(dir / "bad.pcd.tmp"));
  const OrganizedCloud good = test::synthetic_cloud(test::small_camera(), false);
  EXPECT_THROW(write_pcd((dir / "no_such_dir" / "x.pcd").string(), good, PcdEncoding::Binary), Error);
}

TEST(PcdReader, WriterReplacesAnExistingFile) {
  const auto dir = test::temp_dir("pcd_writer_replace");
  const fs::path path = dir / "c.pcd";
  write_bytes(path, "old contents");
  const OrganizedCloud c = test::synthetic_cloud(test::small_camera(), false);
  write_pcd(path.string(), c, PcdEncoding::BinaryCompressed);
  expect_same_cloud(c, read_pcd(path.string()));
}

TEST(PcdReader, DepthFromCloud) {
  OrganizedCloud c;
  c.width = 3;
  c.height = 2;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  c.x = {0, nan, 0, 0, 0, 1};
  c.y = {0, 0, 0, nan, 0, 1};
  c.z = {1.5f, 2, -1, 2, 0, inf};
  c.rgb = std::vector<std::uint8_t>(18, 7);
  c.source = "c.pcd";
  const DepthFrame f = depth_from_cloud(c);
  EXPECT_EQ(f.width, 3);
  EXPECT_EQ(f.height, 2);
  ASSERT_EQ(f.depth_m.size(), 6u);
  EXPECT_EQ(f.depth_m[0], 1.5f);
  for (int i = 1; i < 6; ++i) EXPECT_TRUE(std::isnan(f.depth_m[i])) << i;
  EXPECT_EQ(f.rgb, c.rgb);
  EXPECT_FALSE(f.camera.has_value());
  EXPECT_EQ(f.source, "c.pcd");
}

TEST(PcdReader, ReadsRealFivePeople) {
  VKP_REQUIRE_DATA(path, "five_people/five_people.pcd");
  const OrganizedCloud c = read_pcd(path.string());
  ASSERT_EQ(c.width, 640);
  ASSERT_EQ(c.height, 480);
  EXPECT_EQ(c.rgb.size(), 640u * 480u * 3u);
  const DepthFrame f = depth_from_cloud(c);
  std::size_t valid = 0;
  double sum = 0;
  for (float d : f.depth_m)
    if (std::isfinite(d)) {
      ++valid;
      sum += d;
    }
  EXPECT_EQ(valid, 239075u);  // counted independently of this reader
  EXPECT_GT(sum / valid, 0.5);   // an indoor scene: metres, not millimetres
  EXPECT_LT(sum / valid, 10.0);
  // And it survives our own writer in every encoding.
  const auto dir = test::temp_dir("pcd_real_round_trip");
  for (PcdEncoding e : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    const fs::path out = dir / "copy.pcd";
    write_pcd(out.string(), c, e);
    expect_same_cloud(c, read_pcd(out.string()));
  }
}

}  // namespace
}  // namespace vkp
