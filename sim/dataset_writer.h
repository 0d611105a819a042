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

// A scenario of several cameras (s.cameras > 1) writes DIR/cam0, DIR/cam1, ... (each a dataset
// of one camera), DIR/truth_world.json (world_truth) and a DIR/scenario.json that lists them.
void write_dataset(const Scenario& s, const std::string& out_dir, const WriteOptions& options);

// The folder of camera k in a multi-camera dataset: "cam0", "cam1", ...
std::string camera_folder(int k);

// The floor in the depth/left camera frame (from camera_to_world; the floor is z = 0 there). A
// moving head keeps its height and tilt on the flat floor, so this holds for all its frames.
FloorPlane ground_plane_of(const Scenario& s);

// DIR/scenario.json: scenario, seed, frames, fps, sensors, noise parameters, file names.
std::string scenario_json(const Scenario& s);

}  // namespace vkp::sim
