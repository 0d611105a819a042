// The stereo defaults on pairs they were not chosen on: frames of the simulator's two stereo
// scenarios (textured rooms, people, sensor noise, true disparity of the left view), scored with
// the README metric against OpenCV's StereoBM and StereoSGBM computed here with the settings the
// README uses for teddy (BM block 15; SGBM block 5, P1 = 24 b², P2 = 96 b²). The block-matching and
// SGM defaults were picked on the three Middlebury pairs (docs/methods/stereo_*.md); this checks
// that they still hold elsewhere. Figures print as "[ unseen ] ...".
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "sim/simulator.h"
#include "engine/stereo/block_matcher.h"
#include "eval/disparity_metric.h"
#include "engine/stereo/sgm_matcher.h"
#include "opencv_disparity.h"
#include "test_support.h"

namespace vkp {
namespace {

struct SimPair {
  GrayImage left, right;
  DisparityTruth truth;
  int max_disparity = 0;
};

SimPair sim_pair(const std::string& scenario, uint64_t seed, int frame) {
  const sim::RenderedFrame f = sim::render_frame(sim::make_scenario(scenario, seed, frame + 1), frame);
  SimPair p{to_gray_image(f.left), to_gray_image(f.right), {{f.disparity.cols, f.disparity.rows}, {}}, 0};
  float most = 0;
  for (int y = 0; y < f.disparity.rows; ++y)
    for (int x = 0; x < f.disparity.cols; ++x) {
      const float d = f.disparity.at<uint16_t>(y, x) / static_cast<float>(kDisparityScale);
      p.truth.disparity.push_back(d);
      most = std::max(most, d);
    }
  p.max_disparity = (static_cast<int>(std::ceil(most)) + 16) / 16 * 16;  // the scene's range, rounded up to 16
  return p;
}

void compare(const std::string& scenario, uint64_t seed, int frame) {
  const SimPair p = sim_pair(scenario, seed, frame);
  const cv::Mat l = as_mat(p.left), r = as_mat(p.right);
  cv::Mat bm_disp, sgbm_disp;
  cv::StereoBM::create(p.max_disparity, 15)->compute(l, r, bm_disp);
  cv::StereoSGBM::create(0, p.max_disparity, 5, 24 * 25, 96 * 25)->compute(l, r, sgbm_disp);

  BlockMatcher bm(test::cpu_backend(), default_block_match_params(p.left.shape, p.max_disparity), false);
  SgmParams sp;
  sp.disparities = p.max_disparity;
  const double ours_bm = score_disparity(bm.compute(p.left, p.right), p.truth).bad_fraction();
  const double ours_sgm = score_disparity(compute_sgm(test::cpu_backend(), p.left, p.right, sp), p.truth).bad_fraction();
  const double cv_bm = score_disparity(test::from_opencv_disparity(bm_disp), p.truth).bad_fraction();
  const double cv_sgbm = score_disparity(test::from_opencv_disparity(sgbm_disp), p.truth).bad_fraction();
  std::printf("[ unseen ] %s seed %llu frame %d (D=%d): BM %.3f vs StereoBM %.3f; SGM %.3f vs StereoSGBM %.3f\n",
              scenario.c_str(), static_cast<unsigned long long>(seed), frame, p.max_disparity, ours_bm, cv_bm, ours_sgm,
              cv_sgbm);
  EXPECT_LE(ours_bm, cv_bm) << scenario << ": block matching worse than OpenCV StereoBM";
  EXPECT_LE(ours_sgm, cv_sgbm) << scenario << ": SGM worse than OpenCV StereoSGBM";
}

TEST(StereoUnseenPairs, OverheadFrame) { compare("overhead", 21, 2); }

TEST(StereoUnseenPairs, RobotThermalFrame) { compare("robot-thermal", 21, 2); }

}  // namespace
}  // namespace vkp
