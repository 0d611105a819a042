// The depth-slice detector's model (seed 003): how it slices the depth histogram, how it grows
// and filters regions, how it fits the head-shoulder template, and the fit error below which a
// region is a person, which `vkpeople train slices` sets (train/slices/).
#pragma once
#include <string>

namespace vkp::slices {

struct SliceParams {
  double near_m = 1.0;  // psi of eq. 1
  double far_m = 9.0;   // gamma of eq. 1
  // omega of eq. 4 as a fraction of the image's pixels, so that one model serves any resolution.
  double omega_fraction = 0.0005;
  int max_slices = 32;  // the highest maxima kept (at most kMaxSlices)
  // Eq. 4 over the sequence of local maxima (second-order maxima), or over adjacent bins.
  bool over_maxima = false;
};

struct RegionParams {
  // A slice's contour smaller than this fraction of the image seeds no flood fill.
  double min_contour_fraction = 0.0002;
  // The flood fill takes a neighbour whose code is within flood_codes of the seed's (fixed
  // range), or of the pixel it is reached from (floating range).
  int flood_codes = 3;
  bool fixed_range = true;
  double floor_cut_m = 0.2;  // pixels lower than this above the floor belong to no region
  double max_aspect = 1.7;   // box width / height, at most
  // The area rule, (area_a + area_beta) exp(-area_decay d) pixels, for a camera of
  // reference_focal_px; scaled by fx fy / reference_focal_px^2 for others.
  double area_a = 96882;
  double area_beta = 40000;
  double area_decay = 0.561;
  double reference_focal_px = 525;
  double min_area_fraction = 0.08;  // of the area rule's limit: smaller regions are fragments
  // The region's highest pixel above the floor must lie in [min_top_m, max_top_m]: a person's
  // head height. Not one of the seed's rules; without it wall and shelf regions reaching the
  // ceiling fit the template as well as people do.
  double min_top_m = 1.0;
  double max_top_m = 2.2;
};

struct FitParams {
  // Eq. 5, s = scale_a ln d + scale_b, and the template's pixels per metre at scale s on a
  // camera of focal length fx: s * fx / scale_metre. This scale_metre puts eq. 5 within 11% of
  // the pinhole's fx / d from 2 to 7 m.
  double scale_a = -52.6;
  double scale_b = 130.06;
  double scale_metre = 208;
  int sections = 5;          // vertical sections of the region; the most occupied starts the fit
  // One fit from each section more occupied than its neighbours (start_positions), with
  // sections of at most section_m each, rather than the seed's one from the most occupied.
  bool every_peak = false;
  double section_m = 0.2;
  int iterations = 15;       // RPROP steps
  double c_m = 0.04;         // Perfect Match's error constant c, in template metres
  double initial_step_m = 0.03;
  double max_step_m = 0.15;
};

struct Model {
  SliceParams slices;
  RegionParams regions;
  FitParams fit;
  double max_error = 0.3;  // a region is a person when its fit error is below this
  // Of two detections nearer than this along the floor, the better one is kept.
  double min_separation_m = 0.4;
  // Detections whose centre is farther than this along the optical axis are dropped: where the
  // template is too small to tell a head from clutter. The trainer sets it.
  double max_distance_m = 100;  // 100: no limit

  // Throws Error "name: ..." naming the first field at fault.
  void validate(const std::string& name) const;
};

Model read_model(const std::string& path);
Model parse_model(const std::string& json_text, const std::string& name);
void write_model(const std::string& path, const Model& m);

}  // namespace vkp::slices
