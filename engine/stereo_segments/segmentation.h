// Seed 002's human segmentation (sec. 3.2, eqs. 17-30) on the filtered Y-D plane: near to far,
// the first disparity whose column sum H_d exceeds the image area a person has there (T_d, eq. 17)
// starts a segment; its thickness range (eqs. 20-21) and the column peak of H_y (eqs. 22-23) give
// its place, +-0.4 w_b refined to valleys (eqs. 24-25); its disparity range is widened where the
// evidence goes on (eqs. 26-28); the segment is cut out of Psi-hat (eq. 30) and the search repeats
// until no disparity passes T_d. Axes as the seed's: y = image column, d = disparity.
#pragma once
#include <vector>

#include "engine/kernels/segment_kernels.h"
#include "engine/stereo/yd_params.h"
#include "engine/stereo/yd_plane.h"

namespace vkp::seg {

struct SegmentationOptions {
  // S_b (eq. 18): the mean frontal silhouette area of a person in 3D, taken as fill x height x dw:
  // a 1.7 m person dw = 0.46 m across the shoulders covers about 3/4 of that rectangle (head,
  // neck and legs are narrower than the shoulders).
  double person_height_m = 1.7;
  double silhouette_fill = 0.75;
  // k_d of eq. 17, in Psi-hat's units: the share of a whole person's pixels that reaches the
  // column sum of one bin (the thickness spreads a body over several bins, occlusion and the
  // matcher's holes remove some).
  double k_d = 0.1;
  // d_min: the plane is searched down to the disparity of this range (people farther away are
  // too small for the verification).
  double max_range_m = 8.0;
  // Eq. 27 keeps widening the disparity range while H*_d stays above w_b(d_k) / 8 times this.
  double widen_factor = 1.0;
  int max_segments = 64;  // a bound on the loop; each pass removes mass, so it ends anyway
};

// One person candidate in the Y-D plane.
struct YdSegment {
  int column = 0;                 // y*_k, the peak of H_y (eq. 23)
  int col_lo = 0, col_hi = 0;     // y*_{k,l}, y*_{k,r} after the valley refinement (eq. 25)
  int edge_bin = 0;               // d+_k: the first bin from the near end with H_d > T_d (eq. 17)
  int bin_lo = 0, bin_hi = 0;     // d-*_k, d+*_k (eq. 27), inclusive
  double d_k = 0;                 // the body's centre disparity (eq. 20), px
  double d_star = 0;              // the peak of H*_d in [d-*, d+*] (eq. 28), px
  double edge_ratio = 0;          // H_d / T_d at the edge bin
};

// S_b of eq. 18, m^2.
double silhouette_area_m2(const YdParams& params, const SegmentationOptions& options);
// T_d(d) of eq. 17 at a bin, in Psi-hat's units: k_d S_b (fx/x_v)(fy/x_v) times the column taps'
// sum (a pixel counted in P adds sum G_y to H_d of its own bin, eq. 16).
double person_threshold(const YdParams& params, const YdPlaneShape& shape, int bin, const SegmentationOptions& options);

// The segments, near to far; plane.psi_hat is cut in place (eq. 30).
std::vector<YdSegment> segment_yd_plane(YdPlane& plane, const YdParams& params,
                                        const SegmentationOptions& options = {});

// The segment's region of the disparity map (eq. 29): its columns and the map values that fall
// in its bins (yd_plane_layout.h's rounding).
SegmentBox segment_box(const YdSegment& s, const YdPlaneShape& shape);

}  // namespace vkp::seg
