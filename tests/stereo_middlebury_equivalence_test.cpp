// CPU and Vulkan disparity maps bit for bit on the other two Middlebury pairs (Tsukuba is in
// block_match_equivalence_test.cpp and sgm_equivalence_test.cpp): block matching and semi-global
// matching with the defaults `vkpeople disparity` uses, at the README's disparity ranges.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "engine/stereo/block_matcher.h"
#include "eval/disparity_metric.h"
#include "engine/stereo/sgm_matcher.h"
#include "test_support.h"

namespace vkp {
namespace {

long matched(const DisparityMap& m) {
  return std::count_if(m.values.begin(), m.values.end(), [](uint16_t v) { return v != 0; });
}

void check_pair(const std::string& name) {
  VKP_REQUIRE_DATA(truth, "middlebury/teddy/disp2.png");
  VKP_REQUIRE_VULKAN(vk);
  const MiddleburyPair p = load_middlebury_pair(test::shared_data_dir().string(), name);
  const BlockMatchParams bp = default_block_match_params(p.views.left.shape, p.max_disparity);
  BlockMatcher bm_cpu(test::cpu_backend(), bp, false), bm_vk(*vk, bp, false);
  const DisparityMap bm_want = bm_cpu.compute(p.views.left, p.views.right);
  EXPECT_EQ(bm_vk.compute(p.views.left, p.views.right).values, bm_want.values) << name << ": block matching";
  EXPECT_GT(matched(bm_want), static_cast<long>(bm_want.values.size() / 2)) << name;

  SgmParams sp;
  sp.disparities = p.max_disparity;
  const DisparityMap sgm_want = compute_sgm(test::cpu_backend(), p.views.left, p.views.right, sp);
  EXPECT_EQ(compute_sgm(*vk, p.views.left, p.views.right, sp).values, sgm_want.values) << name << ": SGM";
  EXPECT_GT(matched(sgm_want), static_cast<long>(sgm_want.values.size() / 2)) << name;
}

TEST(StereoMiddleburyEquivalence, Venus) { check_pair("venus"); }

TEST(StereoMiddleburyEquivalence, Teddy) { check_pair("teddy"); }

}  // namespace
}  // namespace vkp
