// The mounds of a filtered Y-D plane: the start of seed 002's segmentation (sec. 3.2), which
// looks for one mound per person. A mound is a cell that is the largest of its neighbourhood:
// +-w_b(d)/2 columns (half a body width, so two people side by side stay two) and the body's
// thickness range [d-, d+] (eq. 6) in disparity.
#pragma once
#include <vector>

#include "engine/stereo/yd_params.h"
#include "engine/stereo/yd_plane.h"

namespace vkp {

struct YdMound {
  int column = 0;          // image column y
  int bin = 0;             // disparity bin
  double disparity = 0;    // px: bin / bins_per_pixel
  float mass = 0;          // Psi-hat at the mound
  // mass / the Psi-hat of a whole person 1.7 m tall at this disparity (expected_person_mass):
  // 1 for a person in full view, about the visible fraction otherwise. This removes the d^2
  // growth of a person's image area, as seed 002's threshold T_d(d) does (eq. 17).
  double strength = 0;
};

struct YdMoundOptions {
  double min_strength = 0.2;   // mounds weaker than this are not listed
  double valley_fraction = 0.5; // the valley must fall below this fraction of the mound
  double person_height_m = 1.7;
};

// Psi-hat at the centre of an upright flat body person_height_m tall and dw wide at disparity d,
// all of it below the height limit and within one disparity bin: the column count
// (person_height_m d / B rows) times the sum of the column weights G_y (the depth weight at the
// centre is 1).
double expected_person_mass(const YdParams& params, const YdPlaneShape& shape, int bin, double person_height_m);

// Mounds strongest first.
std::vector<YdMound> find_yd_mounds(const YdPlane& plane, const YdParams& params, const YdMoundOptions& options = {});

}  // namespace vkp
