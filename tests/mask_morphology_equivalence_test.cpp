// mask_morphology: the CPU reference (rows then columns) against a brute-force square window,
// and against the shader bit for bit, one pass at a time.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <opencv2/imgcodecs.hpp>

#include "engine/kernels/backend.h"
#include "engine/core/error.h"
#include "equivalence_support.h"
#include "kernels_cpu/mask_despeckle.h"
#include "kernels_cpu/mask_morphology.h"
#include "test_support.h"

namespace vkp {
namespace {

// Blocky random masks (so that opening and closing have structure to work on) with isolated
// specks, and shadow bytes that must count as unset.
std::vector<uint8_t> random_mask(int w, int h, double density, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<uint8_t> m(gray_bytes(static_cast<size_t>(w) * h), 0);
  std::vector<double> block((w / 5 + 1) * (h / 5 + 1));
  for (auto& b : block) b = u(rng);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool on = (block[(y / 5) * (w / 5 + 1) + x / 5] < density) != (u(rng) < 0.05);
      m[static_cast<size_t>(y) * w + x] = on ? kLabelForeground : (u(rng) < 0.2 ? kLabelShadow : 0);
    }
  return m;
}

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

struct MorphologyRun {
  std::vector<uint8_t> out;
  bool guard_intact = false;
};

MorphologyRun run(Backend& backend, const std::vector<uint8_t>& mask, const MorphologyParams& p) {
  auto src = backend.create_buffer(mask.size());
  backend.upload(*src, mask.data(), mask.size());
  test::GuardedBuffer dst(backend, mask.size());
  dst.fill_payload(0x5A5A5A5Au);
  Frame recording = backend.begin_frame();
  backend.mask_morphology(*src, p, dst.buffer());
  recording.submit();
  return {dst.download<uint8_t>(), dst.guard_intact()};
}

TEST(MaskMorphology, RowsThenColumnsIsTheSquareOperation) {
  // The separable passes against the square window counted directly, clipping included.
  for (auto [w, h] : {std::pair{1, 1}, {9, 4}, {4, 9}, {37, 23}})
    for (int r : {1, 2, 4})
      for (auto op : {MorphologyOp::kErode, MorphologyOp::kDilate}) {
        const auto mask = random_mask(w, h, 0.5, w * 31 + r);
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
          const auto mask = random_mask(w, h, 0.4, w * 13 + h + r);
          const MorphologyParams p{{w, h}, op, r, axis};
          std::vector<uint8_t> fast(mask.size(), 1), ref(mask.size(), 2);
          cpu::mask_morphology(mask, p, fast);
          cpu::mask_morphology_reference(mask, p, ref);
          EXPECT_EQ(fast, ref) << w << "x" << h << " r" << r << " op" << int(op) << " axis" << int(axis);
        }
}

TEST(MaskMorphologyEquivalence, RandomMasks) {
  VKP_REQUIRE_VULKAN(vk);
  // Widths that are whole words (4, 8, 64, 80) take the shader's word-parallel path, the others
  // its byte-by-byte one; both must agree with the reference.
  for (auto [w, h] : {std::pair{1, 1}, {2, 3}, {5, 1}, {4, 1}, {8, 3}, {37, 23}, {64, 9}, {80, 61}})
    for (int r : {1, 2, 7})
      for (auto op : {MorphologyOp::kErode, MorphologyOp::kDilate})
        for (auto axis : {MorphologyAxis::kRows, MorphologyAxis::kColumns}) {
          SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " r" + std::to_string(r) + " axis " +
                       std::to_string(int(axis)));
          const auto mask = random_mask(w, h, axis == MorphologyAxis::kRows ? 0.1 : 0.6, w * 7 + h + r);
          const MorphologyParams p{{w, h}, op, r, axis};
          const MorphologyRun cpu = run(test::cpu_backend(), mask, p);
          const MorphologyRun gpu = run(*vk, mask, p);
          EXPECT_TRUE(cpu.guard_intact);
          EXPECT_TRUE(gpu.guard_intact);
          EXPECT_EQ(cpu.out, gpu.out);
        }
}

TEST(MaskMorphologyEquivalence, RealImageThresholded) {
  // Teddy's bright pixels as a mask: real shapes, 450x375.
  VKP_REQUIRE_DATA(path, "middlebury/teddy/im2.png");
  VKP_REQUIRE_VULKAN(vk);
  const cv::Mat grey = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(grey.empty());
  std::vector<uint8_t> mask(gray_bytes(grey.total()), 0);
  for (size_t i = 0; i < grey.total(); ++i) mask[i] = grey.data[i] > 120 ? kLabelForeground : 0;
  for (auto op : {MorphologyOp::kErode, MorphologyOp::kDilate})
    for (auto axis : {MorphologyAxis::kRows, MorphologyAxis::kColumns}) {
      const MorphologyParams p{{grey.cols, grey.rows}, op, 2, axis};
      const MorphologyRun cpu = run(test::cpu_backend(), mask, p);
      EXPECT_EQ(cpu.out, run(*vk, mask, p).out);
      EXPECT_NE(cpu.out, mask);  // the operation changed something
    }
}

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

TEST(MaskDespeckleEquivalence, RandomMasks) {
  VKP_REQUIRE_VULKAN(vk);
  for (auto [w, h] : {std::pair{1, 1}, {2, 3}, {5, 1}, {37, 23}, {64, 9}})
    for (int n : {1, 2, 5, 8}) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " n" + std::to_string(n));
      const auto mask = random_mask(w, h, 0.4, w * 5 + h + n);
      auto run_on = [&](Backend& b) {
        auto src = b.create_buffer(mask.size());
        b.upload(*src, mask.data(), mask.size());
        test::GuardedBuffer dst(b, mask.size());
        dst.fill_payload(0x5A5A5A5Au);
        Frame recording = b.begin_frame();
        b.mask_despeckle(*src, {{w, h}, n}, dst.buffer());
        recording.submit();
        EXPECT_TRUE(dst.guard_intact());
        return dst.download<uint8_t>();
      };
      EXPECT_EQ(run_on(test::cpu_backend()), run_on(*vk));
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
  EXPECT_THROW(b.mask_despeckle(*a, {{8, 8}, 0}, *c), Error);
  EXPECT_THROW(b.mask_despeckle(*a, {{8, 8}, 9}, *c), Error);
  EXPECT_THROW(b.mask_despeckle(*a, {{8, 8}, 2}, *a), Error);
  EXPECT_THROW(b.mask_despeckle(*small, {{8, 8}, 2}, *c), Error);
  recording.submit();
}

}  // namespace
}  // namespace vkp
