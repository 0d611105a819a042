// Writes a whole simulated dataset into a folder (layout in docs/simulator.md). Everything goes
// into DIR.tmp-XXXXXX first and is renamed into place at the end, so DIR is never half written;
// an existing DIR is replaced only when it holds a dataset (scenario.json), never other files.
#pragma once
#include <functional>
#include <string>

#include <vkpeople/geometry.hpp>
#include "sim/scenarios.h"

namespace vkp::sim {

struct WriteOptions {
  int threads = 2;                                   // frames rendered at once
  std::function<void(int done, int total)> progress; // called after each frame, from one thread at a time
};

void write_dataset(const Scenario& s, const std::string& out_dir, const WriteOptions& options);

// The floor in the depth/left camera frame (from camera_to_world; the floor is z = 0 there).
FloorPlane ground_plane_of(const Scenario& s);

// DIR/scenario.json: scenario, seed, frames, fps, sensors, noise parameters, file names.
std::string scenario_json(const Scenario& s);

}  // namespace vkp::sim
