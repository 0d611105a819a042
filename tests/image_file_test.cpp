// The checks every image reader makes before OpenCV decodes a file: only PNG, JPEG and PNM pass;
// damage that libpng or libjpeg would report on stderr themselves is our one-line Error instead,
// with nothing printed; a header cannot claim more pixels than any sensor has.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include <vkpeople/io.hpp>
#include "tests/synthetic_cloud.h"
#include "tests/test_support.h"

namespace vkp {
namespace {

namespace fs = std::filesystem;

// Reads path as a grey stereo view and as a thermal image; each must throw a one-line Error
// naming the file and containing `part`, and print nothing.
void expect_refused(const fs::path& path, const std::string& part) {
  for (const auto& read : {std::function<void()>([&] { read_gray_image(path.string()); }),
                           std::function<void()>([&] { read_thermal_image(path.string()); })}) {
    testing::internal::CaptureStderr();
    test::expect_file_error(read, path, part);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "the reader printed on stderr";
  }
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (const char c : bytes) {
    crc ^= static_cast<unsigned char>(c);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

std::string grey_png(const fs::path& dir) {
  cv::imwrite((dir / "grey.png").string(), cv::Mat(3, 4, CV_8UC1, cv::Scalar(90)));
  return test::read_bytes(dir / "grey.png");
}

// The PNG with `extra` inserted after its IHDR chunk (8 bytes of signature, 25 of IHDR).
std::string with_chunk_after_ihdr(const std::string& png, const std::string& extra) {
  return png.substr(0, 33) + extra + png.substr(33);
}

TEST(ImageFile, AcceptsPngJpegAndPnmOnly) {
  const auto dir = test::temp_dir("image_formats");
  for (const char* name : {"v.png", "v.jpg", "v.pgm", "v.ppm"}) {
    const bool grey = std::string(name) == "v.pgm";
    cv::imwrite((dir / name).string(), cv::Mat(3, 4, grey ? CV_8UC1 : CV_8UC3, cv::Scalar(10, 20, 30)));
    testing::internal::CaptureStderr();
    EXPECT_EQ(read_gray_image((dir / name).string()).shape.width, 4) << name;
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << name;
  }
  for (const char* name : {"v.bmp", "v.tiff"}) {
    cv::imwrite((dir / name).string(), cv::Mat(3, 4, CV_8UC1, cv::Scalar(10)));
    expect_refused(dir / name, "not PNG, JPEG, PGM, PPM or PBM");
  }
}

// libpng reports a bad CRC, a broken colour profile or short image data on stderr itself; the
// PNG is now decoded first with handlers that print nothing, and profiles are dropped.
TEST(ImageFile, DamagedPngIsOurOneLineAndNothingPrinted) {
  const auto dir = test::temp_dir("image_png_damage");
  const std::string png = grey_png(dir);
  std::string bad_crc = png;
  const size_t idat = bad_crc.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  const auto length = static_cast<size_t>(static_cast<unsigned char>(bad_crc[idat - 1]));  // a short IDAT
  bad_crc[idat + 4 + length] ^= 0x01;                                                       // its CRC
  test::write_bytes(dir / "bad_crc.png", bad_crc);
  expect_refused(dir / "bad_crc.png", "not a valid PNG (IDAT: CRC error)");

  test::write_bytes(dir / "profile.png", with_chunk_after_ihdr(png, chunk("iCCP", std::string("x\0\0junk", 7))));
  testing::internal::CaptureStderr();
  EXPECT_EQ(read_gray_image((dir / "profile.png").string()).pixels.at(0), 90);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << "a broken profile made libpng print";

  // A whole chunk structure whose IHDR claims more rows than the data holds.
  std::string tall = png;
  tall.replace(20, 4, be32(300));
  tall.replace(29, 4, be32(crc32(tall.substr(12, 17))));
  test::write_bytes(dir / "tall.png", tall);
  expect_refused(dir / "tall.png", "not a valid PNG (Not enough image data)");

  // The command line says one line, ours.
  write_camera_file((dir / "camera.yml").string(), Intrinsics{3.5, 3.5, 1.5, 1.0, 4, 3});
  test::expect_one_line_error("detect --input " + (dir / "bad_crc.png").string() + " --camera " +
                                  (dir / "camera.yml").string(),
                              "bad_crc.png");
}

TEST(ImageFile, HeadersCannotClaimMorePixelsThanAnySensor) {
  const auto dir = test::temp_dir("image_huge");
  std::string ihdr = be32(30000) + be32(30000) + std::string("\x10\x00\x00\x00\x00", 5);
  test::write_bytes(dir / "huge.png", std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) +
                                          chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) +
                                          chunk("IEND", ""));
  expect_refused(dir / "huge.png", "a PNG of 900000000 pixels (at most 67108864)");
  test::write_bytes(dir / "huge.pgm", "P5\n60000 60000\n255\n" + std::string(100, '\0'));
  expect_refused(dir / "huge.pgm", "a PNM of 60000x60000 pixels");
  test::write_bytes(dir / "short.pgm", "P5\n40 30\n255\n" + std::string(100, '\0'));
  expect_refused(dir / "short.pgm", "not a whole PNM (40x30 needs 1200 bytes of data, has 100)");
}

TEST(ImageFile, CorruptJpegIsOurOneLineAndNothingPrinted) {
  const auto dir = test::temp_dir("image_jpeg_damage");
  cv::imwrite((dir / "v.jpg").string(), cv::Mat(16, 16, CV_8UC1, cv::Scalar(100)));
  std::string jpeg = test::read_bytes(dir / "v.jpg");
  const size_t sos = jpeg.find("\xff\xda");
  ASSERT_NE(sos, std::string::npos);
  jpeg.insert(sos, "junk");  // libjpeg: "Corrupt JPEG data: 4 extraneous bytes before marker 0xda"
  test::write_bytes(dir / "junk.jpg", jpeg);
  expect_refused(dir / "junk.jpg", "not a valid JPEG (Corrupt JPEG data: 4 extraneous bytes before marker 0xda)");
}

// Inputs the fuzz targets found: a chunk type of control bytes quoted raw in the message (two
// lines), damage the image libraries reported on stderr themselves, and PNM files whose numbers
// OpenCV's decoder read otherwise than the check did (a comment right after a number, a comment
// ended by a carriage return), so that it complained on stderr.
TEST(ImageFile, FuzzRegressions) {
  expect_refused(test::fuzz_regression("sensor_images_fuzz", "regression-png-chunk-type-control-bytes.png"),
                 "not a whole PNG (truncated in its NG?? chunk)");
  // libpng and libjpeg printing beside our line (the fuzz targets' stderr check found both).
  expect_refused(test::fuzz_regression("sensor_images_fuzz", "regression-png-idat-crc-error.png"),
                 "not a valid PNG (IDAT: CRC error)");
  expect_refused(test::fuzz_regression("sensor_images_fuzz", "regression-jpeg-extraneous-bytes.jpg"),
                 "not a valid JPEG (Corrupt JPEG data: 4 extraneous bytes before marker 0xda)");
  expect_refused(test::fuzz_regression("sensor_images_fuzz", "regression-pgm-ascii-not-a-number.pgm"),
                 "not a valid PNM (ascii value 1 is not a number");
  expect_refused(test::fuzz_regression("sensor_images_fuzz", "regression-pbm-comment-right-after-a-number.pbm"),
                 "not a valid PNM (its header needs width, height and maxval");
  expect_refused(test::fuzz_regression("stereo_views_fuzz", "regression-ppm-comment-ends-at-carriage-return.ppm"),
                 "not a valid PNM (its header needs width, height and maxval");
  // The same comments where OpenCV reads them as comments still pass.
  const auto dir = test::temp_dir("image_pnm_comments");
  test::write_bytes(dir / "commented.pgm", "P2\n# made by hand\r4 1 # width, height\n255\n0 1 2 3\n");
  EXPECT_EQ(read_gray_image((dir / "commented.pgm").string()).pixels, (std::vector<uint8_t>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace vkp
