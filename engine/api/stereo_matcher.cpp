// The three matchers of engine/stereo/ behind StereoMatcher. Block matching and SGM size their
// device buffers to the views of the first compute() and again whenever the size changes.
#include <memory>
#include <optional>
#include <string>

#include <vkpeople/stereo.hpp>

#include "engine/api/backend_choice.h"
#include "engine/core/error.h"
#include "engine/kernels/backend.h"
#include "engine/stereo/block_matcher.h"
#include "engine/stereo/sgm_matcher.h"
#include "engine/stereo/subtraction_stereo.h"

namespace vkp {

namespace {

std::string size_text(const ImageShape& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

void check_views(const GrayImage& left, const GrayImage& right) {
  require(left.shape.pixels() > 0 && left.pixels.size() == left.shape.pixels(),
          "StereoMatcher::compute: the left view is empty or its pixels do not fill its " + size_text(left.shape));
  require(right.shape == left.shape && right.pixels.size() == right.shape.pixels(),
          "StereoMatcher::compute: the right view is " + size_text(right.shape) + ", the left " + size_text(left.shape));
}

void validate_common(const StereoParams& p) {
  require(p.lr_max_diff16 >= 0, "StereoParams::lr_max_diff16: must not be negative, got " + std::to_string(p.lr_max_diff16));
}

BlockMatchParams block_match_params(const StereoParams& p, const ImageShape& shape) {
  validate_common(p);
  require(p.max_disparity >= 1 && p.max_disparity <= kMaxDisparities,
          "StereoParams::max_disparity: block matching searches 1.." + std::to_string(kMaxDisparities) +
              " disparities, got " + std::to_string(p.max_disparity));
  require(p.block >= 3 && p.block <= kMaxBlock && p.block % 2 == 1,
          "StereoParams::block: must be odd and in 3.." + std::to_string(kMaxBlock) + ", got " + std::to_string(p.block));
  require(p.prefilter_cap >= 1 && p.prefilter_cap <= kMaxPrefilterCap,
          "StereoParams::prefilter_cap: must be in 1.." + std::to_string(kMaxPrefilterCap) + ", got " +
              std::to_string(p.prefilter_cap));
  require(p.uniqueness_percent >= 0 && p.uniqueness_percent <= 100,
          "StereoParams::uniqueness_percent: must be in 0..100, got " + std::to_string(p.uniqueness_percent));
  require(p.texture_threshold >= 0,
          "StereoParams::texture_threshold: must not be negative, got " + std::to_string(p.texture_threshold));
  BlockMatchParams b = default_block_match_params(shape, p.max_disparity);
  b.block = p.block;
  b.cost = p.cost == StereoCost::Census ? MatchCost::Census : MatchCost::Sad;
  b.uniqueness_percent = p.uniqueness_percent;
  b.texture_threshold = p.texture_threshold;
  b.prefilter_cap = p.prefilter_cap;
  b.subpixel = p.subpixel;
  return b;
}

SgmParams sgm_params(const StereoParams& p) {
  validate_common(p);
  require(p.max_disparity >= 4 && p.max_disparity <= kSgmMaxDisparities && p.max_disparity % 4 == 0,
          "StereoParams::max_disparity: SGM needs a multiple of 4 in 4.." + std::to_string(kSgmMaxDisparities) +
              ", got " + std::to_string(p.max_disparity));
  require(p.paths == 4 || p.paths == 8, "StereoParams::paths: must be 4 or 8, got " + std::to_string(p.paths));
  require(p.p1 >= 0 && p.p1 <= p.p2 && p.p2 <= kSgmMaxP2,
          "StereoParams::p1, p2: need 0 <= p1 <= p2 <= " + std::to_string(kSgmMaxP2) + ", got " + std::to_string(p.p1) +
              ", " + std::to_string(p.p2));
  require(p.sgm_uniqueness_percent >= 0 && p.sgm_uniqueness_percent <= 99,
          "StereoParams::sgm_uniqueness_percent: must be in 0..99, got " + std::to_string(p.sgm_uniqueness_percent));
  SgmParams s;
  s.disparities = p.max_disparity;
  s.p1 = p.p1;
  s.p2 = p.p2;
  s.paths = p.paths;
  s.uniqueness = p.sgm_uniqueness_percent;
  s.lr_check = p.lr_check;
  s.lr_max_diff16 = p.lr_max_diff16;
  return s;
}

class MatcherBase : public StereoMatcher {
 public:
  explicit MatcherBase(const StereoParams& p) : params_(p), backend_(backend_or_default(p.backend)) {}
  BackendInfo backend() const override { return describe(*backend_); }
  std::vector<KernelTime> last_times() const override { return times_; }

 protected:
  StereoParams params_;
  std::shared_ptr<Backend> backend_;
  std::vector<KernelTime> times_;
};

class BlockMatchingMatcher final : public MatcherBase {
 public:
  explicit BlockMatchingMatcher(const StereoParams& p) : MatcherBase(p) {
    block_match_params(p, {1, 1});  // the fields' errors now, not at the first frame
  }
  StereoMethod method() const override { return StereoMethod::BlockMatching; }

  DisparityMap compute(const GrayImage& left, const GrayImage& right) override {
    check_views(left, right);
    if (params_.foreground)
      require(params_.foreground->shape == left.shape, "StereoParams::foreground: the mask is " +
                                                           size_text(params_.foreground->shape) + " but the views are " +
                                                           size_text(left.shape));
    if (!matcher_ || matcher_->params().shape != left.shape)
      matcher_.emplace(*backend_, block_match_params(params_, left.shape), params_.lr_check);
    DisparityMap map = matcher_->compute(left, right, params_.foreground ? &*params_.foreground : nullptr);
    times_ = matcher_->last_times();
    return map;
  }

 private:
  std::optional<BlockMatcher> matcher_;
};

class SgmStereoMatcher final : public MatcherBase {
 public:
  explicit SgmStereoMatcher(const StereoParams& p) : MatcherBase(p), sgm_(sgm_params(p)) {
    require(!p.foreground, "StereoParams::foreground: SGM matches the whole frame (use BlockMatching for a mask)");
  }
  StereoMethod method() const override { return StereoMethod::Sgm; }

  DisparityMap compute(const GrayImage& left, const GrayImage& right) override {
    check_views(left, right);
    if (!matcher_ || shape_ != left.shape) {
      matcher_ = std::make_unique<SgmMatcher>(*backend_, left.shape, sgm_);
      shape_ = left.shape;
    }
    DisparityMap map = matcher_->match(left, right);
    times_ = matcher_->last_times();
    return map;
  }

 private:
  SgmParams sgm_;
  ImageShape shape_;
  std::unique_ptr<SgmMatcher> matcher_;
};

class SubtractionMatcher final : public MatcherBase {
 public:
  explicit SubtractionMatcher(const StereoParams& p) : MatcherBase(p) {
    require(p.background.has_value(), "StereoParams::background: subtraction stereo needs the person-free views");
    require(!p.foreground, "StereoParams::foreground: subtraction stereo finds the foreground itself");
    const StereoPair& bg = *p.background;
    require(bg.left.shape.pixels() > 0 && bg.right.shape == bg.left.shape,
            "StereoParams::background: the person-free views are empty or of different sizes");
    stereo_.emplace(*backend_, block_match_params(p, bg.left.shape), p.lr_check);
    stereo_->learn(bg.left, bg.right);
    shape_ = bg.left.shape;
  }
  StereoMethod method() const override { return StereoMethod::Subtraction; }

  DisparityMap compute(const GrayImage& left, const GrayImage& right) override {
    check_views(left, right);
    require(left.shape == shape_, "StereoMatcher::compute: the views are " + size_text(left.shape) +
                                      " but the background (StereoParams::background) is " + size_text(shape_));
    DisparityMap map = stereo_->compute(left, right).disparity;
    times_ = stereo_->last_times();
    return map;
  }

 private:
  std::optional<SubtractionStereo> stereo_;
  ImageShape shape_;
};

}  // namespace

const char* to_string(StereoMethod method) {
  switch (method) {
    case StereoMethod::BlockMatching: return "bm";
    case StereoMethod::Sgm: return "sgm";
    case StereoMethod::Subtraction: return "subtraction";
  }
  return "?";
}

std::unique_ptr<StereoMatcher> StereoMatcher::create(StereoMethod method, const StereoParams& params) {
  switch (method) {
    case StereoMethod::BlockMatching: return std::make_unique<BlockMatchingMatcher>(params);
    case StereoMethod::Sgm: return std::make_unique<SgmStereoMatcher>(params);
    case StereoMethod::Subtraction: return std::make_unique<SubtractionMatcher>(params);
  }
  throw Error("StereoMatcher::create: unknown method");
}

}  // namespace vkp
