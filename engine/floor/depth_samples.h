// A grid subsample of a depth frame's valid pixels as oriented 3D points. Fitting a plane that
// covers a tenth of the image needs a few thousand points, not 300,000, and every RANSAC
// hypothesis is one pass over them: the grid keeps that pass short and keeps image
// neighbourhoods (for sampling nearby triples and for local normals) one index away.
#pragma once
#include <cstdint>
#include <vector>

#include <vkpeople/geometry.hpp>
#include <vkpeople/frames.hpp>

namespace vkp {

struct DepthSamples {
  int grid_width = 0, grid_height = 0;  // cells across and down
  int step = 1;                         // pixels per cell side
  std::vector<float> x, y, z;           // camera frame, metres; one per valid cell
  // The local surface normal, facing the camera (n·p < 0); NaN where the neighbours are missing.
  std::vector<float> nx, ny, nz;
  std::vector<int32_t> cell_sample;     // grid cell (row-major) -> index into x/y/z, -1 = no reading
  std::vector<int32_t> sample_cell;     // index into x/y/z -> grid cell

  std::size_t size() const { return z.size(); }
  int cell_x(std::size_t i) const { return sample_cell[i] % grid_width; }
  int cell_y(std::size_t i) const { return sample_cell[i] / grid_width; }
};

// The cell side that puts about target_samples cells on a width x height image (at least 1).
int grid_step_for(int width, int height, int target_samples);

// Back-projects the centre pixel of every step x step cell that holds a reading (finite, > 0),
// and takes each one's normal from the samples two cells away on either side (one side where
// the other is missing): about 2% of the image width each side, long enough that noise tilts a
// floor normal by a few degrees at 3 m, short enough to stay on one surface. Where the two
// halves bend sharply (a crease: floor meeting wall, an object's outline) only the shorter half
// is used.
DepthSamples sample_depth_grid(const DepthFrame& frame, const PinholeCamera& camera, int step);

}  // namespace vkp
