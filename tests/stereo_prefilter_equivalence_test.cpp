// stereo_prefilter (OpenCV StereoBM's x-Sobel, capped): the CPU reference by hand, and the shader
// against it bit for bit on random images, every cap class on each.
#include <gtest/gtest.h>

#include <string>

#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "kernels_cpu/stereo_prefilter.h"
#include "test_support.h"

namespace vkp {
namespace {

TEST(StereoPrefilter, SobelByHand) {
  // A vertical step 0 | 100 gives Sx = 4 * 100 at the edge, capped.
  const ImageShape s{4, 3};
  std::vector<uint8_t> img = {0, 0, 100, 100, 0, 0, 100, 100, 0, 0, 100, 100}, f(12);
  cpu::stereo_prefilter(img, s, 31, f);
  EXPECT_EQ(f[1], 62);  // clamp(400) + 31
  EXPECT_EQ(f[0], 31);  // clamped x-1 = x: Sx = 0
  EXPECT_EQ(f[3], 31);
}

struct PrefilterCase {
  ImageShape shape;
  uint64_t seed;
};

std::string case_name(const PrefilterCase& c) {
  return std::to_string(c.shape.width) + "x" + std::to_string(c.shape.height) + "_seed" + std::to_string(c.seed);
}

void PrintTo(const PrefilterCase& c, std::ostream* os) { *os << case_name(c); }

class StereoPrefilterEquivalence : public testing::TestWithParam<PrefilterCase> {};

// Caps 1 (every gradient saturates), 15 and 31 (OpenCV's default); the message names the cap.
TEST_P(StereoPrefilterEquivalence, RandomImagesBitForBit) {
  VKP_REQUIRE_VULKAN(vk);
  const ImageShape s = GetParam().shape;
  const StereoPair pair = test::random_stepped_pair(s.width, s.height, GetParam().seed, 4);
  for (int cap : {1, 15, 31}) {
    test::KernelCase c;
    c.kernel = "stereo_prefilter cap " + std::to_string(cap);
    c.input("image", pair.left.pixels, gray_bytes(s.pixels())).output("filtered", gray_bytes(s.pixels()), test::Element::kU8);
    c.record = [s, cap](Backend& b, test::KernelBuffers& buf, int) {
      b.stereo_prefilter(buf.in("image"), buf.out("filtered"), s, cap);
    };
    test::expect_equivalent(*vk, c);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, StereoPrefilterEquivalence,
                         testing::Values(PrefilterCase{{1, 1}, 7}, PrefilterCase{{5, 3}, 7}, PrefilterCase{{67, 31}, 7},
                                         PrefilterCase{{320, 240}, 8}),
                         [](const testing::TestParamInfo<PrefilterCase>& p) { return case_name(p.param); });

}  // namespace
}  // namespace vkp
