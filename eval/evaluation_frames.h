// A truth file and a prediction file lined up frame by frame for scoring: frames paired by their
// "frame" number, the floor plane chosen, don't-care persons marked, and each frame's pair
// costs computed once (the AP sweep re-matches a frame many times).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vkpeople/io.hpp>
#include "eval/frame_matching.h"
#include <vkpeople/geometry.hpp>

namespace vkp {

struct EvalOptions {
  MatchRule rule;
  // Truth persons with `visible` below this, or 0 (not one pixel read), are "don't care": a
  // prediction matched to one is neither a true nor a false detection, and leaving one unmatched
  // is no miss.
  double min_visible = 0.0;
};

// Names used in error messages (the paths given on the command line).
struct EvalSources {
  std::string truth = "truth";
  std::string pred = "pred";
};

struct EvalFrame {
  int frame = 0;
  std::vector<Detection> truths, preds;
  std::vector<bool> dont_care;  // per truth
  Eigen::MatrixXd cost;         // truths x preds, pair_cost (+inf: may not match)
};

struct EvalFrames {
  FloorPlane floor;  // the truth's plane, else the prediction's, else a level camera
  std::string floor_source;  // "truth", "pred" or "default (level camera: x-z distance)"
  std::vector<EvalFrame> frames;  // every truth frame, by frame number
  int truths = 0;                 // cared-for truth persons over all frames
  int dont_care = 0;
  int preds = 0;
};

// Throws Error naming the file and frame for a frame number that appears twice, a prediction
// frame absent from the truth, a ground plane whose normal is not unit length, an option out
// of range, or (with box IoU matching) a box without area.
EvalFrames line_up_frames(const DetectionsFile& truth, const DetectionsFile& pred, const EvalOptions& options,
                          const EvalSources& sources);

}  // namespace vkp
