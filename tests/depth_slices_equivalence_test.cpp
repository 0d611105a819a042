// The depth-slice kernels (seed 003): depth_slice_codes against eq. 1 worked by hand at the
// range's edges, slice_histogram and slice_masks against plain loops, the same results for any
// thread count, and the shaders against the CPU bit for bit on random depths and slices and on
// the real five_people frame.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <vkpeople/io.hpp>

#include "engine/core/error.h"
#include "engine/kernels/depth_slice_layout.h"
#include "equivalence_harness.h"
#include "equivalence_support.h"
#include "kernels_cpu/depth_slice_codes.h"
#include "kernels_cpu/slice_histogram.h"
#include "kernels_cpu/slice_masks.h"
#include "kernels_cpu/thread_pool.h"
#include "test_support.h"

namespace vkp {
namespace {

DepthSliceParams params_of(int w, int h, float near_m = 1.0f, float far_m = 9.0f) {
  DepthSliceParams p;
  p.image = {w, h};
  p.near_m = near_m;
  p.far_m = far_m;
  return p;
}

uint8_t code_of(float z) {
  const DepthSliceParams p = params_of(1, 1);
  return depth_slice_code(z, 1000.0f, 9000.0f, p.codes_per_mm());
}

TEST(DepthSliceCodes, FollowEquationOneAtTheEdges) {
  // 256 codes over 8000 mm: 31.25 mm each.
  EXPECT_FLOAT_EQ(params_of(1, 1).codes_per_mm(), 256.0f / 8000.0f);
  EXPECT_EQ(code_of(1.0f), 0);     // psi itself is outside (strict)
  EXPECT_EQ(code_of(1.01f), 1);    // eq. 1 gives 0 here: joins code 1
  EXPECT_EQ(code_of(1.04f), 1);    // 40 mm in: floor(1.28)
  EXPECT_EQ(code_of(1.07f), 2);    // 70 mm in: floor(2.24)
  EXPECT_EQ(code_of(5.0f), 128);   // half way
  EXPECT_EQ(code_of(8.99f), 255);  // floor(255.68)
  EXPECT_EQ(code_of(9.0f), 0);     // gamma itself is outside
  EXPECT_EQ(code_of(0.5f), 0);
  EXPECT_EQ(code_of(12.0f), 0);
  EXPECT_EQ(code_of(0.0f), 0);
  EXPECT_EQ(code_of(-2.0f), 0);
  EXPECT_EQ(code_of(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(code_of(std::numeric_limits<float>::infinity()), 0);
  EXPECT_EQ(code_of(std::numeric_limits<float>::denorm_min()), 0);
}

TEST(DepthSliceCodes, RejectAnInvertedRange) {
  EXPECT_THROW(params_of(1, 1, 9.0f, 1.0f).validate(), Error);
  EXPECT_THROW(params_of(1, 1, 0.0f, 1.0f).validate(), Error);
  EXPECT_THROW(params_of(1, 1, 1.0f, std::numeric_limits<float>::infinity()).validate(), Error);
}

// Depths over 0-11 m, a tenth of them no reading of every kind, some on the code edges exactly.
std::vector<float> random_depths(size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> z(0.0f, 11.0f);
  std::uniform_int_distribution<int> kind(0, 19), edge(0, 256);
  const float specials[] = {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::denorm_min(), 1.0f, 9.0f};
  std::vector<float> out(n);
  for (float& v : out) {
    const int k = kind(rng);
    if (k == 0)
      v = specials[static_cast<size_t>(edge(rng)) % std::size(specials)];
    else if (k == 1)
      v = 1.0f + static_cast<float>(edge(rng)) * 0.03125f;  // a code edge
    else
      v = z(rng);
  }
  return out;
}

std::vector<SliceRange> random_slices(std::mt19937_64& rng, int count) {
  std::uniform_int_distribution<uint32_t> code(0, 255), width(0, 30);
  std::vector<SliceRange> out;
  for (int k = 0; k < count; ++k) {
    const uint32_t lo = code(rng);
    out.push_back({lo, std::min<uint32_t>(255, lo + width(rng))});
  }
  return out;
}

std::vector<uint8_t> cpu_codes(const std::vector<float>& depth, const DepthSliceParams& p, cpu::ThreadPool* pool = nullptr) {
  std::vector<uint8_t> c(gray_bytes(p.image.pixels()), 7);
  cpu::depth_slice_codes(depth, p, c, pool);
  return c;
}

TEST(SliceHistogram, CountsEveryCodeOnceForAnyThreadCount) {
  const DepthSliceParams p = params_of(333, 77);
  const auto codes = cpu_codes(random_depths(p.image.pixels(), 3), p);
  std::vector<uint32_t> want(kSliceBins, 0);
  for (size_t i = 0; i < p.image.pixels(); ++i) ++want[codes[i]];
  cpu::ThreadPool one(1), three(3);
  for (cpu::ThreadPool* pool : {static_cast<cpu::ThreadPool*>(nullptr), &one, &three}) {
    std::vector<uint32_t> got(kSliceBins, 9);
    cpu::slice_histogram(codes, p.image.pixels(), got, pool);
    EXPECT_EQ(got, want);
    EXPECT_EQ(cpu_codes(random_depths(p.image.pixels(), 3), p, pool), codes);
  }
}

TEST(SliceMasks, SetBitKWhereTheCodeIsInSliceK) {
  const std::vector<uint8_t> codes = {0, 1, 5, 6, 10, 11, 255, 0};
  const std::vector<SliceRange> slices = {{0, 5}, {5, 10}, {255, 255}, {3, 3}};
  std::vector<uint32_t> masks(8, 99);
  cpu::slice_masks(codes, 8, slices, masks);
  EXPECT_EQ(masks, (std::vector<uint32_t>{0, 1, 3, 2, 2, 0, 4, 0}));
}

TEST(DepthSliceKernels, RejectBadArguments) {
  Backend& cpu = test::cpu_backend();
  const DepthSliceParams p = params_of(4, 4);
  auto depth = cpu.create_buffer(16 * 4);
  auto codes = cpu.create_buffer(16);
  auto hist = cpu.create_buffer(kSliceHistogramBytes);
  auto masks = cpu.create_buffer(16 * 4);
  auto small = cpu.create_buffer(12);
  EXPECT_THROW(cpu.depth_slice_codes(*depth, *codes, p), Error);  // outside a frame
  Frame recording = cpu.begin_frame();
  EXPECT_THROW(cpu.depth_slice_codes(*small, *codes, p), Error);
  EXPECT_THROW(cpu.depth_slice_codes(*depth, *small, p), Error);
  EXPECT_THROW(cpu.depth_slice_codes(*depth, *codes, params_of(4, 4, 5.0f, 2.0f)), Error);
  EXPECT_THROW(cpu.slice_histogram(*codes, {4, 4}, *small), Error);
  EXPECT_THROW(cpu.slice_histogram(*small, {4, 4}, *hist), Error);
  const std::vector<SliceRange> inverted = {{9, 3}};
  EXPECT_THROW(cpu.slice_masks(*codes, {4, 4}, inverted, *masks), Error);
  const std::vector<SliceRange> too_many(33, SliceRange{1, 2});
  EXPECT_THROW(cpu.slice_masks(*codes, {4, 4}, too_many, *masks), Error);
  EXPECT_THROW(cpu.slice_masks(*codes, {4, 4}, {}, *small), Error);
  recording.submit();
}

test::KernelCase slices_case(const std::vector<float>& depth, const DepthSliceParams& p, std::vector<SliceRange> slices) {
  test::KernelCase c;
  c.kernel = "depth_slice_codes + slice_histogram + slice_masks";
  const size_t pixels = p.image.pixels();
  c.input("depth", depth)
      .output("codes", gray_bytes(pixels), test::Element::kU8)
      .output("histogram", kSliceHistogramBytes, test::Element::kU32)
      .output("masks", slice_mask_bytes(pixels), test::Element::kU32);
  c.record = [p, slices](Backend& b, test::KernelBuffers& buf, int) {
    b.depth_slice_codes(buf.in("depth"), buf.out("codes"), p);
    b.slice_histogram(buf.out("codes"), p.image, buf.out("histogram"));
    b.slice_masks(buf.out("codes"), p.image, slices, buf.out("masks"));
  };
  return c;
}

void expect_equivalent(Backend& vulkan, const std::vector<float>& depth, const DepthSliceParams& p,
                       const std::vector<SliceRange>& slices) {
  const test::KernelCase c = slices_case(depth, p, slices);
  const test::Equivalence e = test::expect_equivalent(vulkan, c);
  // The CPU run against plain loops.
  test::KernelRun want = test::reference_run(c, "plain loops");
  const auto codes = cpu_codes(depth, p);
  std::vector<uint32_t> hist(kSliceBins, 0), masks(p.image.pixels(), 0);
  for (size_t i = 0; i < p.image.pixels(); ++i) {
    ++hist[codes[i]];
    for (size_t k = 0; k < slices.size(); ++k)
      if (codes[i] != 0 && codes[i] >= slices[k].lo && codes[i] <= slices[k].hi) masks[i] |= 1u << k;
  }
  want.set(c, "codes", codes);
  want.set(c, "histogram", hist);
  want.set(c, "masks", masks);
  EXPECT_TRUE(test::outputs_match(c, want, e.cpu));
}

struct SliceCase {
  int w, h, slices;
  uint64_t seed;
};

std::string case_name(const SliceCase& c) {
  return std::to_string(c.w) + "x" + std::to_string(c.h) + "_slices" + std::to_string(c.slices) + "_seed" +
         std::to_string(c.seed);
}

void PrintTo(const SliceCase& c, std::ostream* os) { *os << case_name(c); }

// One suite per kernel, each case running the whole chain and comparing every output, so that
// each kernel is also fed by the other backend's kind of input.
class DepthSliceCodesEquivalence : public testing::TestWithParam<SliceCase> {};
class SliceHistogramEquivalence : public testing::TestWithParam<SliceCase> {};
class SliceMasksEquivalence : public testing::TestWithParam<SliceCase> {};

void run_random_case(const SliceCase& c, uint64_t salt) {
  VKP_REQUIRE_VULKAN(vulkan);
  std::mt19937_64 rng(c.seed + salt);
  const DepthSliceParams p = params_of(c.w, c.h);
  expect_equivalent(*vulkan, random_depths(p.image.pixels(), c.seed + salt), p, random_slices(rng, c.slices));
}

TEST_P(DepthSliceCodesEquivalence, RandomFramesMatchCpuBitForBit) { run_random_case(GetParam(), 0); }
TEST_P(SliceHistogramEquivalence, RandomFramesMatchCpuBitForBit) { run_random_case(GetParam(), 100); }
TEST_P(SliceMasksEquivalence, RandomFramesMatchCpuBitForBit) { run_random_case(GetParam(), 200); }

const auto kSliceCases = testing::Values(SliceCase{1, 1, 0, 1}, SliceCase{7, 5, 1, 2}, SliceCase{97, 61, 5, 3},
                                         SliceCase{320, 240, 17, 4}, SliceCase{640, 480, 32, 5});
std::string param_name(const testing::TestParamInfo<SliceCase>& p) { return case_name(p.param); }
INSTANTIATE_TEST_SUITE_P(Sizes, DepthSliceCodesEquivalence, kSliceCases, param_name);
INSTANTIATE_TEST_SUITE_P(Sizes, SliceHistogramEquivalence, kSliceCases, param_name);
INSTANTIATE_TEST_SUITE_P(Sizes, SliceMasksEquivalence, kSliceCases, param_name);

TEST(DepthSlicesEquivalenceReal, FivePeopleMatchesCpu) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  VKP_REQUIRE_VULKAN(vulkan);
  const DepthFrame f = load_depth_frame(pcd.string(), std::nullopt);
  const DepthSliceParams p = params_of(f.width, f.height);
  // Five people 2-3 m away: codes 32-64 hold many of the frame's readings.
  const auto codes = cpu_codes(f.depth_m, p);
  const size_t near = static_cast<size_t>(std::count_if(codes.begin(), codes.end(), [](uint8_t c) { return c >= 32 && c <= 64; }));
  EXPECT_GT(near, f.depth_m.size() / 20);
  std::mt19937_64 rng(11);
  expect_equivalent(*vulkan, f.depth_m, p, random_slices(rng, 12));
}

}  // namespace
}  // namespace vkp
