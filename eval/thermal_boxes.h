// Image-box truth of thermal frames and the score of box detections against it: the hand
// annotations of ../shared/data/llvip_dev/persons.json (a rider matches by its rider+vehicle box;
// detections centred in an ignore region count neither way), and the same shape made from a
// simulated dataset's thermal labels.
#pragma once
#include <string>
#include <vector>

#include <vkpeople/geometry.hpp>

namespace vkp {

struct ThermalTruthImage {
  std::string file;                // relative to the truth file's folder ("infrared/010001.jpg")
  int width = 0, height = 0;
  std::vector<ImageBox> people;    // the visible body
  std::vector<ImageBox> match;     // what a detection is matched to: the body, or a rider's rider+vehicle box
  std::vector<ImageBox> ignore;    // detections centred here count neither way
};

// persons.json: {"images": [{"file", "width", "height", "persons": [{"box": [x, y, w, h],
// "rider", "vehicle_box"}], "ignore_regions": [[x, y, w, h]] or [{"box": ...}]}]}.
// Throws Error naming the file and the entry.
std::vector<ThermalTruthImage> read_thermal_truth(const std::string& path);

// The images of fold k of n (k in 0..n-1): image j of the list, in file-name order, is in fold j % n.
std::vector<ThermalTruthImage> fold_of(std::vector<ThermalTruthImage> images, int k, int n, bool keep);

struct BoxScore {
  int true_positives = 0, false_positives = 0, misses = 0;
  double precision() const;
  double recall() const;
  double f1() const;
  BoxScore& operator+=(const BoxScore& o);
};

// Greedy matching by IoU, highest first, each truth and detection matched once, at IoU >= min_iou.
BoxScore score_boxes(const std::vector<ImageBox>& detections, const ThermalTruthImage& truth, double min_iou);

}  // namespace vkp
