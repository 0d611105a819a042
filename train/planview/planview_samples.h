// The samples of `vkpeople train planview`: the plan-view detector's own blobs on simulated
// frames, each labelled from the truth: the blob standing on a person (seen well enough) is a
// frontal or a profile sample by the way the person faces the camera, a blob far from everyone is
// a negative, and blobs in between (beside a person, on someone mostly hidden) are left out.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <vkpeople/detections.hpp>
#include <vkpeople/io.hpp>

#include "engine/planview/planview_detector.h"

namespace vkp::planview {

struct LabelOptions {
  double match_m = 0.3;        // a blob within this of a person along the floor is theirs
  double negative_m = 0.6;     // a blob this far from everyone is a negative
  double min_visible = 0.6;    // people seen less are neither positives nor negatives
  double frontal_deg = 45;     // facing within this of the camera (or of its back): frontal
};

// A truth person on the floor, for labelling.
struct TruthPerson {
  Eigen::Vector3d floor_point;  // camera frame
  double visible = 1;
  double facing_deg = 0;        // 0: facing the camera, 180: its back to it
};

// The people of a truth frame on the floor; Error naming `where` when a person has no facing_deg
// (datasets written before the simulator recorded it).
std::vector<TruthPerson> truth_people(const FrameDetections& truth, const FloorPlane& floor, const std::string& where);

// The class of a person by their facing: frontal within frontal_deg of 0 or of 180, else profile.
int class_of_facing(double facing_deg, const LabelOptions& options);

// Per candidate: its class, or -1 (left out). Each person takes at most one candidate: the
// nearest within match_m; the other candidates near them are left out.
std::vector<int> label_candidates(const std::vector<Candidate>& candidates, const std::vector<TruthPerson>& people,
                                  const LabelOptions& options);

struct Sample {
  std::vector<double> features;
  int label = 0;
  int dataset = 0, frame = 0;
};

// Every frame_step-th frame of every dataset through the detector's segmentation and
// description (no classification), with its candidates and truth: visit(dataset, frame,
// candidates, people). The floor is the dataset's true ground plane.
void for_each_frame(Backend& backend, const Model& model, const std::vector<SimDataset>& datasets, int frame_step,
                    const std::function<void(int, int, const std::vector<Candidate>&, const std::vector<TruthPerson>&)>& visit);

}  // namespace vkp::planview
