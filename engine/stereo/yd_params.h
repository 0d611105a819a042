// The body-size constraints of seed 002 (eqs. 4-7) for one stereo rig: what a person of the
// seed's proportions looks like in the disparity image at each disparity d. Seed 002's axes:
// y is the image column, z the image row (0 at the top), d the disparity in pixels.
#pragma once
#include <optional>

#include <vkpeople/geometry.hpp>

namespace vkp {

// A body's disparity interval [d-, d+] (eq. 6).
struct DisparityRange {
  double lo = 0, hi = 0;
};

struct YdParams {
  // Rig. k1 = fx * B (eq. 4: depth x_v = k1 / d), k2 = 1 / B (eq. 5).
  double fx = 0, fy = 0;       // focal lengths, px
  double cy = 0;               // principal row: the seed's z_c (= Ln/2 for its centred camera)
  double baseline_m = 0;       // B, the seed's d_b
  int image_height = 0;        // Ln: rows of the disparity image
  // The floor in the (left) camera frame; its height term is the rig height HR. The seed assumes a
  // level camera (plane y = HR); a tilted rig's plane makes the row limit exact for pitch (roll is
  // ignored: the limit is taken at the principal column).
  FloorPlane floor;
  // Body (Table 2, seed 002), metres.
  double height_limit_m = 2.1;   // HL
  double thickness_m = 0.18;     // dh
  double width_m = 0.46;         // dw

  double k1() const { return fx * baseline_m; }
  double rig_height_m() const { return floor.camera_height(); }
  // x_v = k1 / d (eq. 4); +inf for d <= 0.
  double depth_m(double d) const;
  // [d-, d+] for a body of thickness dh centred at disparity d (eq. 6). d+ is capped at +inf
  // when the body's near face would be at or behind the camera (d >= 2 k1 / dh).
  DisparityRange thickness_range(double d) const;
  // w_b(d) = k2 dw d (eq. 7), px.
  double body_width_px(double d) const;
  // z_h(d): the first image row whose points at disparity d lie at most HL above the floor
  // (eq. 5, generalised to a pitched rig); rows z >= z_h(d) count in P(y, d) (eq. 8). Real-valued;
  // can be negative (everything counts) or beyond the image (nothing counts).
  double row_limit(double d) const;

  // Throws Error naming the first bad field.
  void validate() const;
};

// Table 2 of seed 002: k1 = 31887 mm px at 320x240, HL = 2100, HR = 1375, dh = 180, dw = 460 mm,
// level camera, z_c = 120. The seed does not give its baseline; 90 mm (SRI's Small Vision System
// head) is assumed, which makes f = 354.3 px (48 degrees across 320 px).
YdParams seed002_yd_params();

// From a camera file: the rig's intrinsics and baseline; the floor plane when known (from a
// detector or a simulator's truth), else a level camera at rig_height_m. Body sizes from Table 2.
YdParams yd_params_from_rig(const StereoRig& rig, const std::optional<FloorPlane>& floor, double rig_height_m = 1.375);

}  // namespace vkp
