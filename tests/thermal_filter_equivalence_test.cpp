// The thermal filter bank (eq. 44): one filter's value worked by hand (the top, the clip, the
// lift), the max over an overlapping bank; then the shader against the CPU on random 16-bit
// images and banks and on a real LLVIP infrared frame: within 1e-5 of the filter's range.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <vkpeople/io.hpp>

#include "engine/core/error.h"
#include "engine/kernels/thermal_layout.h"
#include "equivalence_harness.h"
#include "kernels_cpu/thermal_filter.h"
#include "test_support.h"

namespace vkp {
namespace {

TEST(ThermalFilter, OneFilterIsAClippedLiftedGaussian) {
  const ThermalFilter f{3000, 200, 40, 240};
  EXPECT_FLOAT_EQ(cpu::thermal_filter_value(f, 3000), 240);
  // Half a spread out: (240 - 40) e^(-1/4) + 40.
  EXPECT_NEAR(cpu::thermal_filter_value(f, 3100), 200 * std::exp(-0.25) + 40, 1e-3);
  EXPECT_NEAR(cpu::thermal_filter_value(f, 2801), 200 * std::exp(-(199.0 * 199.0) / (200.0 * 200.0)) + 40, 1e-3);
  // At one spread and beyond: clipped to 0, not to the lift.
  EXPECT_EQ(cpu::thermal_filter_value(f, 3200), 0);
  EXPECT_EQ(cpu::thermal_filter_value(f, 2800), 0);
  EXPECT_EQ(cpu::thermal_filter_value(f, 0), 0);
}

TEST(ThermalFilter, TheBankKeepsTheLargestOutput) {
  const std::vector<ThermalFilter> bank = {{100, 50, 10, 100}, {140, 50, 60, 200}};
  const std::vector<uint16_t> img = {100, 120, 140, 189, 200, 40};
  std::vector<float> out(img.size());
  cpu::thermal_filter(img, bank, {{6, 1}, 2}, out);
  EXPECT_FLOAT_EQ(out[0], std::max(100.0f, cpu::thermal_filter_value(bank[1], 100)));
  EXPECT_FLOAT_EQ(out[1], std::max(cpu::thermal_filter_value(bank[0], 120), cpu::thermal_filter_value(bank[1], 120)));
  EXPECT_FLOAT_EQ(out[2], 200);
  EXPECT_GT(out[3], 60);  // inside the second filter only
  EXPECT_EQ(out[4], 0);   // outside both
  EXPECT_EQ(out[5], 0);
}

TEST(ThermalFilter, BadArgumentsAreRefusedByName) {
  Backend& cpu = test::cpu_backend();
  auto image = cpu.create_buffer(thermal_image_bytes(4));
  auto bank = cpu.create_buffer(sizeof(ThermalFilter));
  auto out = cpu.create_buffer(thermal_response_bytes(4));
  Frame f = cpu.begin_frame();
  EXPECT_THROW(cpu.thermal_filter(*image, *bank, {{2, 2}, 0}, *out), Error);
  EXPECT_THROW(cpu.thermal_filter(*image, *bank, {{2, 2}, 2}, *out), Error);  // bank of one
  EXPECT_THROW(cpu.thermal_filter(*image, *bank, {{4, 2}, 1}, *out), Error);  // image too small
  try {
    cpu.thermal_filter(*image, *bank, {{2, 2}, kMaxThermalFilters + 1}, *out);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("thermal_filter filters"), std::string::npos) << e.what();
  }
}

std::vector<ThermalFilter> random_bank(std::mt19937_64& rng, int n, float top) {
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<ThermalFilter> bank(static_cast<size_t>(n));
  for (ThermalFilter& f : bank) {
    f.mean = top * u(rng);
    f.spread = 1 + top * 0.2f * u(rng);
    f.low = 100 * u(rng);
    f.high = f.low + 155 * u(rng);
  }
  return bank;
}

test::KernelCase filter_case(const std::vector<uint16_t>& img, const ImageShape& s,
                             const std::vector<ThermalFilter>& bank, float range) {
  test::KernelCase c;
  c.kernel = "thermal_filter";
  c.input("image", img, thermal_image_bytes(s.pixels()));
  c.input("bank", bank);
  c.output("response", thermal_response_bytes(s.pixels()), test::Element::kF32,
           test::Tolerance::absolute(1e-5 * range));
  const ThermalFilterParams p{s, static_cast<int>(bank.size())};
  c.record = [p](Backend& b, test::KernelBuffers& buf, int) {
    b.thermal_filter(buf.in("image"), buf.in("bank"), p, buf.out("response"));
  };
  return c;
}

struct Case {
  int w, h, filters;
  uint64_t seed;
};

class ThermalFilterEquivalence : public testing::TestWithParam<Case> {};

TEST_P(ThermalFilterEquivalence, RandomImagesAndBanksMatchCpu) {
  VKP_REQUIRE_VULKAN(vulkan);
  const Case k = GetParam();
  const ImageShape s{k.w, k.h};
  std::mt19937_64 rng(k.seed);
  // Odd seeds: kelvin x 100 around a room's temperatures; even: the full 16-bit range.
  const bool kelvin = k.seed % 2 == 1;
  std::uniform_int_distribution<int> room(27000, 32000), any(0, 65535);
  std::vector<uint16_t> img(s.pixels());
  for (uint16_t& v : img) v = static_cast<uint16_t>(kelvin ? room(rng) : any(rng));
  std::vector<ThermalFilter> bank = random_bank(rng, k.filters, kelvin ? 32000.0f : 65535.0f);
  // A value exactly at a filter's mean, and one exactly at its clip edge (whole-number mean and spread).
  bank[0].mean = std::round(bank[0].mean), bank[0].spread = std::max(1.0f, std::round(bank[0].spread));
  if (!img.empty()) img[0] = static_cast<uint16_t>(bank[0].mean);
  if (img.size() > 1 && bank[0].mean + bank[0].spread <= 65535) img[1] = static_cast<uint16_t>(bank[0].mean + bank[0].spread);
  test::expect_equivalent(*vulkan, filter_case(img, s, bank, 255));
}

INSTANTIATE_TEST_SUITE_P(Sizes, ThermalFilterEquivalence,
                         testing::Values(Case{1, 1, 1, 1}, Case{7, 5, 3, 2}, Case{97, 61, 8, 3},
                                         Case{320, 240, 2, 5}, Case{640, 480, 8, 6}),
                         [](const testing::TestParamInfo<Case>& p) {
                           return std::to_string(p.param.w) + "x" + std::to_string(p.param.h) + "_seed" +
                                  std::to_string(p.param.seed);
                         });

TEST(ThermalFilterEquivalenceReal, LlvipInfraredFrameMatchesCpu) {
  VKP_REQUIRE_DATA(path, "llvip_dev/infrared/010001.jpg");
  VKP_REQUIRE_VULKAN(vulkan);
  const ThermalImage t = read_thermal_image(path.string());
  ASSERT_EQ(t.shape.width, 1280);
  // A bank around the bright people and the mid-grey monument of this street at night.
  const std::vector<ThermalFilter> bank = {{220, 60, 80, 255}, {150, 30, 0, 90}};
  const test::KernelCase c = filter_case(t.values, t.shape, bank, 255);
  const test::Equivalence e = test::expect_equivalent(*vulkan, c);
  const std::vector<float> r = e.cpu.get<float>(c, "response");
  const auto lit = std::count_if(r.begin(), r.end(), [](float v) { return v > 0; });
  EXPECT_GT(lit, 1000);                                   // people and stone pass
  EXPECT_LT(lit, static_cast<long>(r.size()) / 2);        // the dark street does not
}

}  // namespace
}  // namespace vkp
