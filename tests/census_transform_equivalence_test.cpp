// Census transform: the CPU reference against its definition, and the shader against the CPU
// bit for bit on random and real images.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "engine/kernels/backend.h"
#include "engine/core/error.h"
#include "engine/kernels/census.h"
#include "equivalence_harness.h"
#include "kernels_cpu/census_transform.h"
#include "test_support.h"

namespace vkp {
namespace {

// Grey levels from a narrow range as well, so that equal neighbours (not darker) are common.
std::vector<uint8_t> random_image(const ImageShape& s, uint64_t seed, int levels) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> v(0, levels - 1);
  std::vector<uint8_t> img(gray_bytes(s.pixels()), 0);
  for (size_t i = 0; i < s.pixels(); ++i) img[i] = static_cast<uint8_t>(v(rng) * (255 / (levels - 1)));
  return img;
}

std::vector<uint32_t> cpu_codes(const std::vector<uint8_t>& img, const ImageShape& s) {
  std::vector<uint32_t> codes(s.pixels() * kCensusWords);
  cpu::census_transform(img, s, codes);
  return codes;
}

test::KernelCase census_case(const std::vector<uint8_t>& img, const ImageShape& s) {
  test::KernelCase c;
  c.kernel = "census_transform";
  c.input("image", img, gray_bytes(s.pixels())).output("codes", census_bytes(s.pixels()), test::Element::kU32);
  c.record = [s](Backend& b, test::KernelBuffers& buf, int) { b.census_transform(buf.in("image"), buf.out("codes"), s); };
  return c;
}

TEST(CensusTransform, BitsFollowTheDocumentedWindowOrder) {
  // 11x9 image, centre pixel (5, 4) = 100; neighbour k is made darker only for chosen k.
  const ImageShape s{11, 9};
  std::vector<uint8_t> img(gray_bytes(s.pixels()), 200);
  auto set = [&](int x, int y, uint8_t v) { img[static_cast<size_t>(y) * s.width + x] = v; };
  set(5, 4, 100);
  set(1, 1, 50);   // (dx, dy) = (-4, -3): bit 0
  set(4, 4, 50);   // (-1, 0): bit 30
  set(6, 4, 100);  // (+1, 0), equal: not darker, bit 31 stays 0
  set(9, 7, 99);   // (+4, +3): bit 61, the last
  const auto codes = cpu_codes(img, s);
  const size_t p = 4 * 11 + 5;
  EXPECT_EQ(codes[2 * p], (1u << 0) | (1u << 30));
  EXPECT_EQ(codes[2 * p + 1], 1u << (61 - 32));
}

TEST(CensusTransform, BordersClampToTheEdgePixel) {
  // On a 1x1 image every neighbour is the pixel itself: never darker.
  const std::vector<uint8_t> one(4, 7);
  EXPECT_EQ(cpu_codes(one, {1, 1}), (std::vector<uint32_t>{0, 0}));
  // A left column darker than the rest: at x = 0 the window's left half (clamped) is the centre
  // itself, so only the right half can be darker; at x = 1 the left columns are the dark ones.
  const ImageShape s{6, 1};
  const std::vector<uint8_t> ramp{10, 20, 30, 40, 50, 60, 0, 0};
  const auto codes = cpu_codes(ramp, s);
  EXPECT_EQ(codes[0] | codes[1], 0u);  // x = 0: nothing darker than 10
  EXPECT_NE(codes[2] | codes[3], 0u);  // x = 1: 10 is darker than 20
}

TEST(CensusTransform, RejectsBadArguments) {
  Backend& cpu = test::cpu_backend();
  auto image = cpu.create_buffer(gray_bytes(64));
  auto codes = cpu.create_buffer(census_bytes(64));
  EXPECT_THROW(cpu.census_transform(*image, *codes, {8, 8}), Error);  // outside a frame
  Frame recording = cpu.begin_frame();
  EXPECT_THROW(cpu.census_transform(*image, *codes, {0, 8}), Error);
  EXPECT_THROW(cpu.census_transform(*image, *codes, {9, 8}), Error);  // codes too small
  auto small_codes = cpu.create_buffer(census_bytes(64) - 4);
  EXPECT_THROW(cpu.census_transform(*image, *small_codes, {8, 8}), Error);
  recording.submit();
}

struct CensusCase {
  ImageShape shape;
  uint64_t seed;  // of the first image; one more for each grey-level count
};

std::string case_name(const CensusCase& c) {
  return std::to_string(c.shape.width) + "x" + std::to_string(c.shape.height) + "_seed" + std::to_string(c.seed);
}

void PrintTo(const CensusCase& c, std::ostream* os) { *os << case_name(c); }

class CensusTransformEquivalence : public testing::TestWithParam<CensusCase> {};

// Two, five and 256 grey levels on each image: with few levels equal neighbours are common.
TEST_P(CensusTransformEquivalence, RandomImagesBitForBit) {
  VKP_REQUIRE_VULKAN(vulkan);
  const CensusCase& p = GetParam();
  uint64_t seed = p.seed;
  for (int levels : {2, 5, 256}) {
    const auto img = random_image(p.shape, seed++, levels);
    test::KernelCase c = census_case(img, p.shape);
    c.kernel += ", " + std::to_string(levels) + " grey levels";
    const test::Equivalence e = test::expect_equivalent(*vulkan, c);
    test::KernelRun want = test::reference_run(c, "cpu::census_transform");
    want.set(c, "codes", cpu_codes(img, p.shape));
    EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, CensusTransformEquivalence,
                         testing::Values(CensusCase{{1, 1}, 1}, CensusCase{{3, 2}, 4}, CensusCase{{2, 9}, 7},
                                         CensusCase{{17, 5}, 10}, CensusCase{{61, 43}, 13},
                                         CensusCase{{160, 120}, 16}),
                         [](const testing::TestParamInfo<CensusCase>& p) { return case_name(p.param); });

TEST(CensusTransformEquivalenceReal, MiddleburyTsukubaBitForBit) {
  VKP_REQUIRE_DATA(path, "middlebury/tsukuba/scene1.row3.col3.ppm");
  VKP_REQUIRE_VULKAN(vulkan);
  const cv::Mat grey = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(grey.empty()) << path;
  const ImageShape s{grey.cols, grey.rows};
  std::vector<uint8_t> img(gray_bytes(s.pixels()), 0);
  for (int y = 0; y < s.height; ++y) std::copy_n(grey.ptr<uint8_t>(y), s.width, img.data() + y * s.width);
  const test::KernelCase c = census_case(img, s);
  const auto want = test::expect_equivalent(*vulkan, c).cpu.get<uint32_t>(c, "codes");
  EXPECT_EQ(want, cpu_codes(img, s));
  // A textured scene: most codes are neither all-darker nor none-darker.
  size_t mixed = 0;
  for (size_t p = 0; p < s.pixels(); ++p) mixed += (want[2 * p] | want[2 * p + 1]) != 0 && want[2 * p] != ~0u;
  EXPECT_GT(mixed, s.pixels() * 9 / 10);
}

}  // namespace
}  // namespace vkp
