// One interface for the stereo matchers: a rectified 8-bit pair to the left view's disparity.
//
//   auto sgm = vkp::StereoMatcher::create(vkp::StereoMethod::Sgm, {.max_disparity = 128});
//   vkp::DisparityMap d = sgm->compute(pair.left, pair.right);    // round(16 d), 0 = no match
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vkpeople/backend.hpp>
#include <vkpeople/detections.hpp>
#include <vkpeople/frames.hpp>

namespace vkp {

enum class StereoMethod {
  BlockMatching,  // window costs (SAD of prefiltered views, or census), winner takes all
  Sgm,            // semi-global matching of census costs (Hirschmüller 2008)
  Subtraction,    // background subtraction on both views, then block matching of the foreground only (seed 000)
};
const char* to_string(StereoMethod method);  // "bm", "sgm", "subtraction"

enum class StereoCost { Sad, Census };  // block matching's window cost

struct StereoParams {
  // Where the kernels run; default (null): create_backend(BackendKind::Auto).
  std::shared_ptr<Backend> backend;
  int max_disparity = 64;         // candidates d = 0 .. max_disparity-1 pixels; a multiple of 4 for Sgm
  bool lr_check = false;          // drop pixels whose right-view match disagrees by more than lr_max_diff16
  int lr_max_diff16 = 16;         // 1/16 px: 16 = 1 px (OpenCV's disp12MaxDiff)

  // Block matching and Subtraction:
  int block = 11;                 // odd window side, pixels, 3..31
  StereoCost cost = StereoCost::Sad;
  int uniqueness_percent = 5;     // the winner c is dropped when a candidate > 1 px away costs <= c*(100+u)/100
  int texture_threshold = 0;      // Sad: windows flatter than this are dropped
  int prefilter_cap = 31;         // Sad: the x-Sobel prefilter's clamp, 1..31
  bool subpixel = true;           // parabola through the costs at d-1, d, d+1 (4 fractional bits)
  std::optional<GrayImage> foreground;  // BlockMatching: match only where nonzero (0 elsewhere)

  // Sgm:
  int p1 = 30;                    // penalty of a 1 px disparity step between path neighbours (census costs 0..62)
  int p2 = 100;                   // penalty of a larger jump
  int paths = 8;                  // 4 or 8 aggregation directions
  int sgm_uniqueness_percent = 0; // 0 = off

  // Subtraction: the person-free views the background model learns first (required).
  std::optional<StereoPair> background;
};

class StereoMatcher {
 public:
  virtual ~StereoMatcher() = default;

  // Throws Error naming the StereoParams field at fault.
  static std::unique_ptr<StereoMatcher> create(StereoMethod method, const StereoParams& params = {});

  // The left view's disparity map. Both views 8-bit grey of one size (the size of the first
  // call's views for Subtraction, whose background model is of that size); Error otherwise.
  virtual DisparityMap compute(const GrayImage& left, const GrayImage& right) = 0;

  virtual StereoMethod method() const = 0;
  virtual BackendInfo backend() const = 0;
  // Device time of each kernel of the last compute().
  virtual std::vector<KernelTime> last_times() const = 0;
};

}  // namespace vkp
