#include <vkpeople/io.hpp>
#include "eval/disparity_metric.h"

#include <cmath>

#include "engine/core/error.h"

namespace vkp {

namespace {

struct PairFiles {
  const char* name;
  const char* left;
  const char* right;
  const char* truth;
  float truth_scale;  // truth file value = scale * disparity (README table)
  int max_disparity;
  int opencv_block;
};

// ../shared/data/README.md, "middlebury/".
constexpr PairFiles kPairs[] = {
    {"tsukuba", "scene1.row3.col3.ppm", "scene1.row3.col4.ppm", "truedisp.row3.col3.pgm", 16.0f, 16, 21},
    {"venus", "im2.ppm", "im6.ppm", "disp2.pgm", 8.0f, 32, 21},
    {"teddy", "im2.png", "im6.png", "disp2.png", 4.0f, 64, 15},
};

DisparityTruth read_truth(const std::string& path, float scale) {
  const GrayImage img = read_gray_image(path);
  DisparityTruth t;
  t.shape = img.shape;
  t.disparity.resize(img.pixels.size());
  for (size_t i = 0; i < img.pixels.size(); ++i) t.disparity[i] = static_cast<float>(img.pixels[i]) / scale;
  return t;
}

}  // namespace

DisparityScore score_disparity(const DisparityMap& map, const DisparityTruth& truth, int border, double tolerance_px) {
  require(map.shape == truth.shape, "score_disparity: map is " + std::to_string(map.shape.width) + "x" +
                                        std::to_string(map.shape.height) + " but the truth is " +
                                        std::to_string(truth.shape.width) + "x" + std::to_string(truth.shape.height));
  require(border >= 0, "score_disparity: negative border");
  DisparityScore s;
  const int w = map.shape.width, h = map.shape.height;
  for (int y = border; y < h - border; ++y)
    for (int x = border; x < w - border; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const float t = truth.disparity[i];
      if (!(t > 0)) continue;  // unknown truth
      ++s.scored;
      const uint16_t v = map.values[i];
      if (v == 0) {
        ++s.missing;
      } else if (std::abs(static_cast<double>(v) / kDisparityScale - t) > tolerance_px) {
        ++s.wrong;
      }
    }
  return s;
}

const std::vector<std::string>& middlebury_pair_names() {
  static const std::vector<std::string> names = {"tsukuba", "venus", "teddy"};
  return names;
}

MiddleburyPair load_middlebury_pair(const std::string& data_dir, const std::string& name) {
  for (const PairFiles& p : kPairs) {
    if (name != p.name) continue;
    const std::string dir = data_dir + "/middlebury/" + p.name + "/";
    MiddleburyPair out{p.name, read_stereo_pair(dir + p.left, dir + p.right), read_truth(dir + p.truth, p.truth_scale),
                       p.max_disparity, p.opencv_block};
    require(out.truth.shape == out.views.left.shape, dir + p.truth + ": truth size differs from the left view");
    return out;
  }
  throw Error("middlebury: unknown pair '" + name + "' (expected tsukuba, venus or teddy)");
}

}  // namespace vkp
