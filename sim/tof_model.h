// A time-of-flight camera: the MESA SwissRanger SR-3100 of seed 001 (176x144 pixels, 47.5° x 39.6°
// field of view, 20 MHz modulation). It measures the radial range r of each pixel from the phase of
// the returned light. With the LEDs beside the lens, the direct return of a Lambertian surface is
//   A = ρ·cosθ / r²            (ρ: near-IR reflectivity, θ: incidence angle, r in m)
// and the range noise falls with the return (shot noise):
//   σ_r = σ_ref · sqrt(A_ref / A),  A_ref = 1 (ρ = 1, θ = 0, r = 1 m)
// Light also reaches a surface after bouncing off another (multipath): where two surfaces face each
// other (a floor-wall junction, a corner) the second bounce adds a return whose path is longer, and
// the pixel reads a little long. Pixels whose return is too weak, or beyond the non-ambiguity range
// c/(2·f_mod) = 7.5 m, have no reading; at depth edges a pixel sees both surfaces and reports a
// range in between ("flying pixels").
#pragma once
#include <random>
#include <vector>

#include "sim/renderer.h"
#include "sim/scene.h"

namespace vkp::sim {

struct TofParams {
  // σ_r at A_ref. Seed 001 gives the SR-3100's resolution as 22 mm at 3 m; on a ρ = 0.8 target
  // (A = 0.089) that is σ_ref = 22 mm · sqrt(0.089) = 6.6 mm.
  double sigma_ref_m = 0.0066;
  // Below: no reading. The SR-3100 reads a ρ = 0.5 floor from 2.5 m up out to 7.5 m (A = 0.003
  // there, σ_r ≈ 12 cm) and drops black cloth (ρ ≈ 0.05) beyond about 5 m.
  double amplitude_min = 0.002;
  double max_range_m = 7.5;     // non-ambiguity range c/(2·f_mod) at 20 MHz
  double min_range_m = 0.3;     // seed 001: 0.3-7.5 m
  double modulation_hz = 20e6;
  double edge_jump_m = 0.15;    // neighbours differing by more than this make a mixed pixel
  double mixed_pixel_probability = 0.5;
  // Multipath: the scene is lit a second time by the image's own surfaces, sampled as one emitter
  // per multipath_block x multipath_block pixels (tof_multipath below). 0 turns it off.
  int multipath_block = 8;
  double amplitude_scale = 20000; // amplitude image value per unit A (16-bit)
};

double tof_range_sigma(double amplitude, const TofParams& p);

// The light each pixel receives after one bounce off another visible surface, as the phasor sum
// (real, imaginary) of amplitude·exp(i·2π·f_mod·path/c). Each block of the image is an emitter: lit
// by the camera with the power of the block's solid angle Ω, it sends ρ_j·Ω·cosα/π per steradian
// towards a point that receives it with cosβ/d², so the point's return gains
//   A_ij = ρ_i·ρ_j·Ω_j·cosα_j·cosβ_i / (π·d_ij²)       over the path r_j + d_ij + r_i,
// d_ij² floored at the emitter's area. Occlusion between the two surfaces is not tested.
struct Multipath {
  std::vector<double> re, im;
};
Multipath tof_multipath(const Scene& scene, const GBuffer& g, const View& view, const TofParams& p);

struct TofFrame {
  std::vector<float> depth_m;       // z (m), 0 = no reading
  std::vector<uint16_t> amplitude;  // A·amplitude_scale, saturated at 65535
};
TofFrame tof_measure(const Scene& scene, const GBuffer& g, const View& view, const TofParams& p, std::mt19937_64& rng);

}  // namespace vkp::sim
