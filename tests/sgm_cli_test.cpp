// vkpeople disparity --method sgm: the PNG it writes is the map compute_sgm gives with the
// defaults, on both backends.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/stereo/sgm_matcher.h"
#include "engine/stereo/stereo_image.h"
#include "test_support.h"

namespace vkp {
namespace {

TEST(SgmCli, TsukubaMapIsComputeSgmsOnBothBackends) {
  VKP_REQUIRE_DATA(left, "middlebury/tsukuba/scene1.row3.col3.ppm");
  VKP_REQUIRE_DATA(right, "middlebury/tsukuba/scene1.row3.col4.ppm");
  const StereoPair pair = read_stereo_pair(left.string(), right.string());
  SgmParams params;
  params.disparities = 16;
  const DisparityMap want = compute_sgm(test::cpu_backend(), pair.left, pair.right, params);
  const auto dir = test::temp_dir("sgm_cli");
  for (const char* backend : {"cpu", "vulkan"}) {
    const auto out = dir / (std::string(backend) + ".png");
    const auto r = test::run_vkpeople("disparity --method sgm --left " + left.string() + " --right " + right.string() +
                                          " --max-disparity 16 --backend " + backend + " --out " + out.string() +
                                          " --json",
                                      "2>/dev/null");
    ASSERT_EQ(r.status, 0) << backend << ": " << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"], "sgm");
    EXPECT_EQ(read_disparity_png(out.string()).values, want.values) << backend;
  }
}

}  // namespace
}  // namespace vkp
