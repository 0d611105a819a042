// Semi-global matching against OpenCV's StereoSGBM on the Middlebury pairs, both computed here
// and scored with the one stereo metric (engine/stereo/disparity_metric.h): ours must be no
// worse, pair by pair, with the same parameters for every pair except the disparity range.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include <opencv2/calib3d.hpp>

#include "engine/stereo/disparity_metric.h"
#include "engine/stereo/sgm_matcher.h"
#include "test_support.h"

namespace vkp {
namespace {

// ../shared/data/README.md: SGBM block 3/3/5, P1 = 24 b^2, P2 = 96 b^2, max disparity 16/32/64.
const std::map<std::string, int> kSgbmBlock = {{"tsukuba", 3}, {"venus", 3}, {"teddy", 5}};

DisparityMap opencv_sgbm(const StereoPair& views, int max_disparity, int block) {
  const auto mat = [](const GrayImage& g) {
    return cv::Mat(g.shape.height, g.shape.width, CV_8UC1, const_cast<uint8_t*>(g.pixels.data()));
  };
  cv::Mat disp;
  cv::StereoSGBM::create(0, max_disparity, block, 24 * block * block, 96 * block * block)
      ->compute(mat(views.left), mat(views.right), disp);
  DisparityMap map{views.left.shape, std::vector<uint16_t>(views.left.shape.pixels())};
  for (int y = 0; y < disp.rows; ++y)
    for (int x = 0; x < disp.cols; ++x) {
      const int16_t v = disp.at<int16_t>(y, x);  // 16 d, negative = no match: the same scale as ours
      map.values[static_cast<size_t>(y) * disp.cols + x] = v > 0 ? static_cast<uint16_t>(v) : 0;
    }
  return map;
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
