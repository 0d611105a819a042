// The Kinect v1 depth sensor (structured light, 640x480, f = 525 px). It measures the disparity
// d = f·b/z of its projected IR pattern against a reference, with sub-pixel steps of 1/8 px, so
//   depth noise   σ_z(z) = z²/(f·b) · sqrt(σ_d² + q²/12)   (grows with z squared)
//   depth steps   Δz(z) = z²/(f·b) · q                      (quantisation of d: 7 mm at 1.5 m,
//                                                            8 cm at 5 m)
// (Khoshelham & Elberink 2012 model the same way). The projector sits b = 7.5 cm to the right of
// the IR camera, so surfaces it cannot light — the band left of every foreground edge — have no
// reading (shadow holes). The pattern's dots must come back bright enough to be matched: dark,
// glossy, far or grazing surfaces read nothing, in blotches rather than single pixels, since the
// matcher works on a 9x9 window. Beside depth edges that window straddles both surfaces: the pixel
// reads nothing, or takes the other side's depth (edges come out ragged by a pixel or two). When
// depth is registered to the colour camera (OpenNI's depth_registered), the depth view covers only
// part of the colour image and the borders read nothing.
#pragma once
#include <random>
#include <vector>

#include "sim/renderer.h"
#include "sim/scene.h"

namespace vkp::sim {

// Columns and rows at the image borders without a reading.
struct ImageMargin {
  int left = 0, top = 0, right = 0, bottom = 0;
};

struct KinectParams {
  double baseline_m = 0.075;         // projector to IR camera, along +x
  double disparity_sigma_px = 0.11;  // σ_d: gives σ_z ≈ 2.9 mm·z² (z in m) with f = 525
  double disparity_step_px = 0.125;  // q: 1/8-pixel sub-pixel resolution
  double min_range_m = 0.5;          // the data sheet's 0.8-4 m "practical" range; readings go 0.5-8 m
  double max_range_m = 8.0;
  double min_cos_incidence = 0.17;   // no return beyond ~80° incidence
  // The pattern's return ρ·cosθ/z² below this (times a blotchy factor 0.5-1.5 per pixel) reads
  // nothing: a ρ = 0.5 floor seen from 1 m up drops out from about 4.5 m, black cloth (ρ ≈ 0.05)
  // beyond about 3 m frontally, nearer at its silhouette.
  double return_min = 0.005;
  double dropout_blotch_px = 4.0;    // feature size of the blotches (about the matching window)
  double edge_jump = 0.05;           // relative depth step that counts as an edge
  double edge_dropout = 0.3;         // probability that a pixel beside an edge reads nothing
  double edge_bleed = 0.2;           // probability that it reads the nearer neighbour's depth instead
  ImageMargin margin;                // registration borders (the scenarios draw them per seed)
};

// σ_z at depth z for focal length f (m): the model above, for documentation and tests.
double kinect_depth_sigma(double z, double f, const KinectParams& p);

// Which pixels the projector cannot see: scanning each row from the right, a pixel is lit only
// when its projector column u - f·b/z lies left of every projector column to its right.
std::vector<uint8_t> projector_shadow(const GBuffer& g, double f, double baseline_m);

// Depth in metres (0 = no reading). The scene gives each surface's near-IR reflectivity.
std::vector<float> kinect_depth(const Scene& scene, const GBuffer& g, double f, const KinectParams& p,
                                std::mt19937_64& rng);

}  // namespace vkp::sim
