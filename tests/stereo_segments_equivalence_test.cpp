// The segmentation kernels, CPU against Vulkan: the floor cut on random disparity maps under level,
// pitched and rolled floors (bit for bit: the test has no divide, engine/kernels/segment_kernels.h),
// and the segment cut-out with random, overlapping boxes (bit for bit), both against a host
// reference of their definitions.
#include <gtest/gtest.h>

#include <random>

#include "engine/core/error.h"
#include "engine/stereo_segments/stereo_segmenter.h"
#include "equivalence_harness.h"
#include "kernels_cpu/disparity_floor_cut.h"
#include "kernels_cpu/disparity_segment_cut.h"
#include "test_support.h"
#include "yd_test_inputs.h"

namespace vkp {
namespace {

struct Case {
  int w, h;
  uint64_t seed;
};

std::string case_name(const testing::TestParamInfo<Case>& p) {
  return std::to_string(p.param.w) + "x" + std::to_string(p.param.h) + "_seed" + std::to_string(p.param.seed);
}

const auto kSizes = testing::Values(Case{1, 1, 1}, Case{7, 5, 2}, Case{97, 61, 3}, Case{320, 240, 4}, Case{640, 480, 5});

FloorPlane random_floor(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> tilt(-0.3, 0.3), height(0.8, 2.0);
  Eigen::Vector3d n(tilt(rng) * 0.3, -1, tilt(rng));
  n.normalize();
  FloorPlane f;
  f.coeffs << n, height(rng);
  return f;
}

DisparityFloorCutParams random_cut(const ImageShape& s, std::mt19937_64& rng) {
  const double fx = 531.4 * s.width / 640.0;
  return seg::floor_cut_params(Intrinsics{fx, fx, (s.width - 1) / 2.0, (s.height - 1) / 2.0, s.width, s.height}, 0.12,
                               random_floor(rng), 0.12);
}

class DisparityFloorCutEquivalence : public testing::TestWithParam<Case> {};

TEST_P(DisparityFloorCutEquivalence, RandomMapsAndFloorsMatchCpu) {
  VKP_REQUIRE_VULKAN(vulkan);
  const Case k = GetParam();
  const ImageShape s{k.w, k.h};
  std::mt19937_64 rng(k.seed);
  const std::vector<uint16_t> d = test::random_disparity(s, 64, k.seed);
  const DisparityFloorCutParams p = random_cut(s, rng);
  test::KernelCase c;
  c.kernel = "disparity_floor_cut";
  c.input("disparity", d, disparity_bytes(s.pixels()));
  c.output("out", disparity_bytes(s.pixels()), test::Element::kU16);
  c.record = [p](Backend& b, test::KernelBuffers& buf, int) { b.disparity_floor_cut(buf.in("disparity"), p, buf.out("out")); };
  const test::Equivalence e = test::expect_equivalent(*vulkan, c);
  test::KernelRun want = test::reference_run(c);
  std::vector<uint16_t> ref(d.size());
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = static_cast<size_t>(y) * s.width + x;
      ref[i] = d[i] != 0 && cpu::above_floor_cut(p, x, y, d[i]) ? d[i] : 0;
    }
  want.set(c, "out", ref);
  EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
}

INSTANTIATE_TEST_SUITE_P(Sizes, DisparityFloorCutEquivalence, kSizes, case_name);

std::vector<SegmentBox> random_boxes(const ImageShape& s, int n, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> col(-2, s.width + 1), value(0, 64 * 16 + 40);
  std::vector<SegmentBox> out(static_cast<size_t>(n));
  for (SegmentBox& b : out) {
    b.col_lo = col(rng);
    b.col_hi = b.col_lo + col(rng) / 3;
    b.value_lo = value(rng);
    b.value_hi = b.value_lo + value(rng) / 4;
  }
  return out;
}

class DisparitySegmentCutEquivalence : public testing::TestWithParam<Case> {};

TEST_P(DisparitySegmentCutEquivalence, RandomBoxesMatchCpu) {
  VKP_REQUIRE_VULKAN(vulkan);
  const Case k = GetParam();
  const ImageShape s{k.w, k.h};
  std::mt19937_64 rng(k.seed);
  const std::vector<uint16_t> d = test::random_disparity(s, 64, k.seed);
  const std::vector<SegmentBox> boxes = random_boxes(s, static_cast<int>(1 + k.seed * 7 % 40), rng);
  test::KernelCase c;
  c.kernel = "disparity_segment_cut";
  c.input("disparity", d, disparity_bytes(s.pixels()));
  c.input("segments", boxes);
  c.output("labels", segment_label_bytes(s.pixels()), test::Element::kU16);
  c.output("rest", disparity_bytes(s.pixels()), test::Element::kU16);
  const DisparitySegmentCutParams p{s, static_cast<int>(boxes.size())};
  c.record = [p](Backend& b, test::KernelBuffers& buf, int) {
    b.disparity_segment_cut(buf.in("disparity"), buf.in("segments"), p, buf.out("labels"), buf.out("rest"));
  };
  const test::Equivalence e = test::expect_equivalent(*vulkan, c);
  test::KernelRun want = test::reference_run(c);
  std::vector<uint16_t> labels(d.size()), rest(d.size());
  for (size_t i = 0; i < d.size(); ++i) {
    const int first = cpu::first_segment(boxes, static_cast<int>(i % s.width), d[i]);
    labels[i] = static_cast<uint16_t>(first + 1);
    rest[i] = first < 0 ? d[i] : 0;
  }
  want.set(c, "labels", labels);
  want.set(c, "rest", rest);
  EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
}

INSTANTIATE_TEST_SUITE_P(Sizes, DisparitySegmentCutEquivalence, kSizes, case_name);

TEST(DisparitySegmentCut, BadArgumentsAreRefusedByName) {
  Backend& cpu = test::cpu_backend();
  auto d = cpu.create_buffer(disparity_bytes(4));
  auto boxes = cpu.create_buffer(sizeof(SegmentBox));
  auto labels = cpu.create_buffer(segment_label_bytes(4)), rest = cpu.create_buffer(disparity_bytes(4));
  Frame f = cpu.begin_frame();
  EXPECT_THROW(cpu.disparity_segment_cut(*d, *boxes, {{2, 2}, 2}, *labels, *rest), Error);  // one box held
  EXPECT_THROW(cpu.disparity_segment_cut(*d, *boxes, {{2, 2}, kMaxSegmentBoxes + 1}, *labels, *rest), Error);
  EXPECT_THROW(cpu.disparity_segment_cut(*d, *boxes, {{2, 2}, 1}, *labels, *labels), Error);
  EXPECT_THROW(cpu.disparity_floor_cut(*d, {{2, 2}, 0, 0, 0, 0, 0}, *rest), Error);  // fx B = 0
  EXPECT_THROW(cpu.disparity_floor_cut(*d, {{4, 2}, 0, 0, 0, 1, 0}, *rest), Error);  // map too small
}

}  // namespace
}  // namespace vkp
