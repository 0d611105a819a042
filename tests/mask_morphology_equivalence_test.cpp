// mask_morphology: the CPU reference (rows then columns) against a brute-force square window,
// and against the shader bit for bit, one pass at a time.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "engine/kernels/backend.h"
#include "engine/core/error.h"
#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "kernels_cpu/mask_morphology.h"
#include "test_support.h"

namespace vkp {
namespace {

std::vector<uint8_t> brute_force(const std::vector<uint8_t>& src, const MorphologyParams& p) {
  const int w = p.shape.width, h = p.shape.height;
  std::vector<uint8_t> out(gray_bytes(p.shape.pixels()), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int set = 0, total = 0;
      for (int dy = -p.radius; dy <= p.radius; ++dy)
        for (int dx = -p.radius; dx <= p.radius; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          ++total;
          set += src[static_cast<size_t>(ny) * w + nx] == kLabelForeground;
        }
      const bool on = p.op == MorphologyOp::kErode ? set == total : set > 0;
      out[static_cast<size_t>(y) * w + x] = on ? kLabelForeground : 0;
    }
  return out;
}

test::KernelCase morphology_case(const std::vector<uint8_t>& mask, const MorphologyParams& p) {
  test::KernelCase c;
  c.kernel = std::string("mask_morphology ") + (p.op == MorphologyOp::kErode ? "erode" : "dilate") + " radius " +
             std::to_string(p.radius) + (p.axis == MorphologyAxis::kRows ? " rows" : " columns");
  c.input("src", mask).output("dst", mask.size(), test::Element::kU8);
  c.record = [p](Backend& b, test::KernelBuffers& buf, int) { b.mask_morphology(buf.in("src"), p, buf.out("dst")); };
  return c;
}

TEST(MaskMorphology, RowsThenColumnsIsTheSquareOperation) {
  // The separable passes against the square window counted directly, clipping included.
  for (auto [w, h] : {std::pair{1, 1}, {9, 4}, {4, 9}, {37, 23}})
    for (int r : {1, 2, 4})
      for (auto op : {MorphologyOp::kErode, MorphologyOp::kDilate}) {
        const auto mask = test::random_label_mask(w, h, 0.5, w * 31 + r);
        std::vector<uint8_t> rows(mask.size()), got(mask.size());
        cpu::mask_morphology(mask, {{w, h}, op, r, MorphologyAxis::kRows}, rows);
        cpu::mask_morphology(rows, {{w, h}, op, r, MorphologyAxis::kColumns}, got);
        EXPECT_EQ(got, brute_force(mask, {{w, h}, op, r})) << w << "x" << h << " r" << r << " op" << int(op);
      }
}

TEST(MaskMorphology, PrefixSumPassesMatchTheWindowVisitingReference) {
  for (auto [w, h] : {std::pair{1, 1}, {1, 9}, {9, 1}, {37, 23}, {64, 48}})
    for (int r : {1, 3, 7})
      for (auto op : {MorphologyOp::kErode, MorphologyOp::kDilate})
        for (auto axis : {MorphologyAxis::kRows, MorphologyAxis::kColumns}) {
          const auto mask = test::random_label_mask(w, h, 0.4, w * 13 + h + r);
          const MorphologyParams p{{w, h}, op, r, axis};
          std::vector<uint8_t> fast(mask.size(), 1), ref(mask.size(), 2);
          cpu::mask_morphology(mask, p, fast);
          cpu::mask_morphology_reference(mask, p, ref);
          EXPECT_EQ(fast, ref) << w << "x" << h << " r" << r << " op" << int(op) << " axis" << int(axis);
        }
}

struct MaskCase {
  int width, height;
  uint64_t seed;
};

std::string case_name(const MaskCase& c) {
  return std::to_string(c.width) + "x" + std::to_string(c.height) + "_seed" + std::to_string(c.seed);
}

void PrintTo(const MaskCase& c, std::ostream* os) { *os << case_name(c); }

class MaskMorphologyEquivalence : public testing::TestWithParam<MaskCase> {};

// Every radius class (1, 2, the maximum 7), both operations and both axes on each mask; the
// failure message names the combination.
TEST_P(MaskMorphologyEquivalence, RandomMasksBitForBit) {
  VKP_REQUIRE_VULKAN(vk);
  const auto [w, h, seed] = GetParam();
  for (int r : {1, 2, 7})
    for (auto op : {MorphologyOp::kErode, MorphologyOp::kDilate})
      for (auto axis : {MorphologyAxis::kRows, MorphologyAxis::kColumns}) {
        const auto mask = test::random_label_mask(w, h, axis == MorphologyAxis::kRows ? 0.1 : 0.6, seed + r);
        test::expect_equivalent(*vk, morphology_case(mask, {{w, h}, op, r, axis}));
      }
}

// Widths that are whole words (4, 8, 64, 80) take the shader's word-parallel path, the others
// its byte-by-byte one; both must agree with the reference.
INSTANTIATE_TEST_SUITE_P(Sizes, MaskMorphologyEquivalence,
                         testing::Values(MaskCase{1, 1, 8}, MaskCase{2, 3, 17}, MaskCase{5, 1, 36}, MaskCase{4, 1, 29},
                                         MaskCase{8, 3, 59}, MaskCase{37, 23, 282}, MaskCase{64, 9, 457},
                                         MaskCase{80, 61, 621}),
                         [](const testing::TestParamInfo<MaskCase>& p) { return case_name(p.param); });

TEST(MaskMorphologyEquivalenceReal, TeddyThresholded) {
  // Teddy's bright pixels as a mask: real shapes, 450x375.
  VKP_REQUIRE_DATA(path, "middlebury/teddy/im2.png");
  VKP_REQUIRE_VULKAN(vk);
  const cv::Mat grey = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(grey.empty());
  std::vector<uint8_t> mask(gray_bytes(grey.total()), 0);
  for (size_t i = 0; i < grey.total(); ++i) mask[i] = grey.data[i] > 120 ? kLabelForeground : 0;
  for (auto op : {MorphologyOp::kErode, MorphologyOp::kDilate})
    for (auto axis : {MorphologyAxis::kRows, MorphologyAxis::kColumns}) {
      const test::KernelCase c = morphology_case(mask, {{grey.cols, grey.rows}, op, 2, axis});
      EXPECT_NE(test::expect_equivalent(*vk, c).cpu.get<uint8_t>(c, "dst"), mask);  // the operation changed something
    }
}

TEST(MaskMorphology, RejectsBadArguments) {
  Backend& b = test::cpu_backend();
  auto a = b.create_buffer(64), c = b.create_buffer(64), small = b.create_buffer(60);
  Frame recording = b.begin_frame();
  EXPECT_THROW(b.mask_morphology(*a, {{8, 8}, MorphologyOp::kErode, 0}, *c), Error);
  EXPECT_THROW(b.mask_morphology(*a, {{8, 8}, MorphologyOp::kErode, 8}, *c), Error);
  EXPECT_THROW(b.mask_morphology(*a, {{8, 8}, MorphologyOp::kErode, 1}, *a), Error);
  EXPECT_THROW(b.mask_morphology(*small, {{8, 8}, MorphologyOp::kDilate, 1}, *c), Error);
  EXPECT_THROW(b.mask_morphology(*a, {{8, 8}, static_cast<MorphologyOp>(2), 1}, *c), Error);
  EXPECT_THROW(b.mask_morphology(*a, {{8, 8}, MorphologyOp::kErode, 1, static_cast<MorphologyAxis>(2)}, *c), Error);
  recording.submit();
}

}  // namespace
}  // namespace vkp
