// Block matching with the project's defaults against OpenCV's StereoBM with the README's
// settings, on the three Middlebury pairs, both scored by the README metric (engine/stereo/
// disparity_metric.h): ours must be no worse on any pair. Only max disparity differs per pair.
#include <gtest/gtest.h>

#include <cstdio>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "engine/stereo/block_matcher.h"
#include "eval/disparity_metric.h"
#include "opencv_disparity.h"
#include "test_support.h"

namespace vkp {
namespace {

DisparityMap opencv_bm(const MiddleburyPair& p) {
  const auto bm = cv::StereoBM::create(p.max_disparity, p.opencv_block);
  cv::Mat disp;
  bm->compute(as_mat(p.views.left), as_mat(p.views.right), disp);
  return test::from_opencv_disparity(disp);
}

TEST(StereoBmAccuracy, NoWorseThanOpenCvStereoBmOnEachMiddleburyPair) {
  VKP_REQUIRE_DATA(dir, "middlebury/teddy/disp2.png");
  for (const std::string& name : middlebury_pair_names()) {
    const MiddleburyPair p = load_middlebury_pair(test::shared_data_dir().string(), name);
    BlockMatcher ours(test::cpu_backend(), default_block_match_params(p.views.left.shape, p.max_disparity), false);
    const double mine = score_disparity(ours.compute(p.views.left, p.views.right), p.truth).bad_fraction();
    const double theirs = score_disparity(opencv_bm(p), p.truth).bad_fraction();
    std::printf("[ accuracy ] %-8s bad: vkpeople BM %.3f, OpenCV StereoBM %.3f\n", name.c_str(), mine, theirs);
    EXPECT_LE(mine, theirs) << name;
  }
}

TEST(StereoBmAccuracy, OpenCvStereoBmScoresAsTheReadmeSays) {
  // The README's figures, so that a change in the metric or the loader shows up here.
  VKP_REQUIRE_DATA(dir, "middlebury/teddy/disp2.png");
  const std::pair<const char*, double> readme[] = {{"tsukuba", 0.141}, {"venus", 0.139}, {"teddy", 0.310}};
  for (const auto& [name, bad] : readme) {
    const MiddleburyPair p = load_middlebury_pair(test::shared_data_dir().string(), name);
    EXPECT_NEAR(score_disparity(opencv_bm(p), p.truth).bad_fraction(), bad, 0.0015) << name;
  }
}

}  // namespace
}  // namespace vkp
