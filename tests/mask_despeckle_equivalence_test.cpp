// mask_despeckle: the CPU reference on hand-made specks and lines, and the shader against it bit
// for bit on random masks, every neighbour threshold on each.
#include <gtest/gtest.h>

#include <string>

#include "engine/core/error.h"
#include "engine/kernels/backend.h"
#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "kernels_cpu/mask_despeckle.h"
#include "test_support.h"

namespace vkp {
namespace {

TEST(MaskDespeckle, KeepsLinesAndRemovesSpecks) {
  // A 1-px diagonal line (2 neighbours inside, 1 at its ends), an isolated pixel, a 2-px pair.
  std::vector<uint8_t> m(gray_bytes(12 * 8), 0);
  for (int i = 1; i < 7; ++i) m[i * 12 + i] = kLabelForeground;
  m[2 * 12 + 10] = kLabelForeground;
  m[6 * 12 + 9] = m[6 * 12 + 10] = kLabelForeground;
  std::vector<uint8_t> out(m.size());
  cpu::mask_despeckle(m, {{12, 8}, 2}, out);
  for (int i = 2; i < 6; ++i) EXPECT_EQ(out[i * 12 + i], kLabelForeground) << i;
  EXPECT_EQ(out[1 * 12 + 1], 0);  // line ends have one neighbour
  EXPECT_EQ(out[2 * 12 + 10], 0);
  EXPECT_EQ(out[6 * 12 + 9], 0);
  cpu::mask_despeckle(m, {{12, 8}, 1}, out);
  EXPECT_EQ(out[1 * 12 + 1], kLabelForeground);
  EXPECT_EQ(out[6 * 12 + 9], kLabelForeground);
  EXPECT_EQ(out[2 * 12 + 10], 0);
}

struct DespeckleCase {
  int width, height;
};

std::string case_name(const DespeckleCase& c) { return std::to_string(c.width) + "x" + std::to_string(c.height); }

void PrintTo(const DespeckleCase& c, std::ostream* os) { *os << case_name(c); }

class MaskDespeckleEquivalence : public testing::TestWithParam<DespeckleCase> {};

// Thresholds 1 (only isolated pixels go), 2 (the default), 5 and 8 (only interiors stay); the
// failure message names the threshold.
TEST_P(MaskDespeckleEquivalence, RandomMasksBitForBit) {
  VKP_REQUIRE_VULKAN(vk);
  const auto [w, h] = GetParam();
  for (int n : {1, 2, 5, 8}) {
    const auto mask = test::random_label_mask(w, h, 0.4, w * 5 + h + n);
    const DespeckleParams p{{w, h}, n};
    test::KernelCase c;
    c.kernel = "mask_despeckle min_neighbours " + std::to_string(n);
    c.input("src", mask).output("dst", mask.size(), test::Element::kU8);
    c.record = [p](Backend& b, test::KernelBuffers& buf, int) { b.mask_despeckle(buf.in("src"), p, buf.out("dst")); };
    test::expect_equivalent(*vk, c);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, MaskDespeckleEquivalence,
                         testing::Values(DespeckleCase{1, 1}, DespeckleCase{2, 3}, DespeckleCase{5, 1},
                                         DespeckleCase{37, 23}, DespeckleCase{64, 9}, DespeckleCase{80, 61}),
                         [](const testing::TestParamInfo<DespeckleCase>& p) { return case_name(p.param); });

TEST(MaskDespeckle, RejectsBadArguments) {
  Backend& b = test::cpu_backend();
  auto a = b.create_buffer(64), c = b.create_buffer(64), small = b.create_buffer(60);
  Frame recording = b.begin_frame();
  EXPECT_THROW(b.mask_despeckle(*a, {{8, 8}, 0}, *c), Error);
  EXPECT_THROW(b.mask_despeckle(*a, {{8, 8}, 9}, *c), Error);
  EXPECT_THROW(b.mask_despeckle(*a, {{8, 8}, 2}, *a), Error);
  EXPECT_THROW(b.mask_despeckle(*small, {{8, 8}, 2}, *c), Error);
  recording.submit();
}

}  // namespace
}  // namespace vkp
