// Semi-global matching against OpenCV's StereoSGBM on the Middlebury pairs, both computed here
// and scored with the one stereo metric (eval/disparity_metric.h): ours must be no
// worse, pair by pair, with the same parameters for every pair except the disparity range.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include <opencv2/calib3d.hpp>

#include "eval/disparity_metric.h"
#include "engine/stereo/sgm_matcher.h"
#include "opencv_disparity.h"
#include "test_support.h"

namespace vkp {
namespace {

// ../shared/data/README.md: SGBM block 3/3/5, P1 = 24 b^2, P2 = 96 b^2, max disparity 16/32/64.
const std::map<std::string, int> kSgbmBlock = {{"tsukuba", 3}, {"venus", 3}, {"teddy", 5}};

DisparityMap opencv_sgbm(const StereoPair& views, int max_disparity, int block) {
  cv::Mat disp;
  cv::StereoSGBM::create(0, max_disparity, block, 24 * block * block, 96 * block * block)
      ->compute(as_mat(views.left), as_mat(views.right), disp);
  return test::from_opencv_disparity(disp);
}

TEST(SgmAccuracy, NoWorseThanOpenCvStereoSgbmOnMiddlebury) {
  VKP_REQUIRE_DATA(readme, "README.md");
  const std::string data = test::shared_data_dir().string();
  for (const std::string& name : middlebury_pair_names()) {
    const MiddleburyPair pair = load_middlebury_pair(data, name);
    SgmParams params;  // the project's defaults
    params.disparities = pair.max_disparity;
    const double ours =
        score_disparity(compute_sgm(test::cpu_backend(), pair.views.left, pair.views.right, params), pair.truth)
            .bad_fraction();
    const double opencv =
        score_disparity(opencv_sgbm(pair.views, pair.max_disparity, kSgbmBlock.at(name)), pair.truth).bad_fraction();
    std::printf("[ sgm      ] %-8s bad %.3f   OpenCV StereoSGBM bad %.3f\n", name.c_str(), ours, opencv);
    RecordProperty(name + "_sgm_bad", std::to_string(ours));
    RecordProperty(name + "_opencv_sgbm_bad", std::to_string(opencv));
    EXPECT_LE(ours, opencv) << name;
  }
}

}  // namespace
}  // namespace vkp
