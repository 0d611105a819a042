// The harness itself, on the CPU backend alone: what it must catch (payload left unwritten, a
// write past an output, a value off by more than its tolerance) and what its failure says.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <string>

#include "equivalence_harness.h"
#include "test_support.h"

namespace vkp {
namespace {

// copy_buffer of `copied` bytes into an output declared `declared` bytes long.
test::KernelCase copy_case(const std::vector<uint32_t>& data, size_t declared, size_t copied) {
  test::KernelCase c;
  c.kernel = "copy_buffer";
  c.input("src", data).output("dst", declared, test::Element::kU32);
  c.record = [copied](Backend& b, test::KernelBuffers& buf, int) { b.copy_buffer(buf.in("src"), buf.out("dst"), copied); };
  return c;
}

TEST(EquivalenceHarness, PayloadLeftUnwrittenFails) {
  const std::vector<uint32_t> data(16, 7u);
  const test::KernelCase c = copy_case(data, 64, 60);  // the last word is never written
  const auto a = test::run_case(test::cpu_backend(), c, test::kCpuFill);
  const auto b = test::run_case(test::cpu_backend(), c, test::kVulkanFill);
  const testing::AssertionResult r = test::outputs_match(c, a, b);
  ASSERT_FALSE(r);
  const std::string message = r.message();
  EXPECT_NE(message.find("1 of 16 elements differ; first at index 15"), std::string::npos) << message;
  EXPECT_TRUE(test::outputs_match(c, a, test::run_case(test::cpu_backend(), c, test::kCpuFill)))
      << "the same fill on both sides hides it: why the backends' fills differ";
}

TEST(EquivalenceHarness, WritePastAnOutputFails) {
  const std::vector<uint32_t> data(16, 7u);
  const test::KernelCase c = copy_case(data, 60, 64);  // one word into the guard
  const auto run = test::run_case(test::cpu_backend(), c, test::kCpuFill);
  const testing::AssertionResult r = test::outputs_match(c, run, run);
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.message()).find("guard overwritten"), std::string::npos) << r.message();
}

TEST(EquivalenceHarness, InPlaceOutputsStartFromTheirContents) {
  test::KernelCase c;
  c.kernel = "none";
  c.in_place("state", std::vector<uint32_t>{1, 2, 3}, test::Element::kU32);
  c.record = [](Backend&, test::KernelBuffers&, int) {};
  EXPECT_EQ(test::run_case(test::cpu_backend(), c, test::kCpuFill).get<uint32_t>(c, "state"),
            (std::vector<uint32_t>{1, 2, 3}));
}

TEST(EquivalenceHarness, FloatTolerances) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(test::Tolerance::exact().agree(1.5f, 1.5f));
  EXPECT_FALSE(test::Tolerance::exact().agree(1.5f, std::nextafter(1.5f, 2.0f)));
  EXPECT_FALSE(test::Tolerance::exact().agree(0.0f, -0.0f));
  EXPECT_TRUE(test::Tolerance::absolute(1e-4).agree(10.0f, 10.00009f));
  EXPECT_FALSE(test::Tolerance::absolute(1e-4).agree(10.0f, 10.0002f));
  EXPECT_TRUE(test::Tolerance::relative(1e-5).agree(1000.0f, 1000.009f));
  EXPECT_FALSE(test::Tolerance::relative(1e-5).agree(1000.0f, 1000.02f));
  EXPECT_TRUE(test::Tolerance::relative(1e-5).agree(0.0f, 9e-6f)) << "relative to max(1, |want|)";
  const float one = 1.0f, three_up = std::nextafter(std::nextafter(std::nextafter(one, 2.0f), 2.0f), 2.0f);
  EXPECT_TRUE(test::Tolerance::ulp(3).agree(one, three_up));
  EXPECT_FALSE(test::Tolerance::ulp(3).agree(one, std::nextafter(three_up, 2.0f)));
  EXPECT_FALSE(test::Tolerance::ulp(3).agree(0.0f, std::numeric_limits<float>::denorm_min())) << "0 must be 0";
  EXPECT_FALSE(test::Tolerance::relative(1.0).agree(nan, -nan)) << "NaNs agree by their bits alone";
  EXPECT_TRUE(test::Tolerance::exact().agree(nan, nan));
  test::Tolerance any_nan = test::Tolerance::relative(1e-5);
  any_nan.any_nan_matches = true;
  EXPECT_TRUE(any_nan.agree(nan, -nan));
  EXPECT_FALSE(any_nan.agree(nan, 1.0f));
  EXPECT_FALSE(test::Tolerance::absolute(1e30).agree(1.0f, std::bit_cast<float>(test::kVulkanFill)))
      << "a fill word is NaN: no tolerance passes a float left unwritten";
}

TEST(EquivalenceHarness, FailureNamesTheFieldAndBothValues) {
  test::KernelCase c;
  c.kernel = "pairs";
  c.output("out", 16, {test::Element::kF32, test::Element::kU32}, test::Tolerance::absolute(0.5));
  test::KernelRun want = test::reference_run(c, "want"), got = test::reference_run(c, "got");
  want.set(c, "out", std::vector<uint32_t>{std::bit_cast<uint32_t>(1.0f), 4, std::bit_cast<uint32_t>(2.0f), 5});
  got.set(c, "out", std::vector<uint32_t>{std::bit_cast<uint32_t>(1.25f), 4, std::bit_cast<uint32_t>(2.0f), 6});
  const testing::AssertionResult r = test::outputs_match(c, want, got);
  ASSERT_FALSE(r) << "1.25 is within 0.5 of 1, but 6 is not 5";
  const std::string message = r.message();
  EXPECT_NE(message.find("first at index 1 field 1: want 5"), std::string::npos) << message;
  EXPECT_NE(message.find("got 6"), std::string::npos) << message;
}

}  // namespace
}  // namespace vkp
