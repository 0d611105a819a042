#include "train/planview/planview_samples.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/error.h"

namespace vkp::planview {

std::vector<TruthPerson> truth_people(const FrameDetections& truth, const FloorPlane& floor, const std::string& where) {
  std::vector<TruthPerson> out;
  for (const Detection& d : truth.detections) {
    require(d.facing_deg.has_value(), where + ": truth person " + std::to_string(d.id.value_or(-1)) +
                                          " has no facing_deg (a dataset from before the simulator wrote it: "
                                          "simulate it again)");
    out.push_back({floor.project(d.center), d.visible.value_or(1.0), *d.facing_deg});
  }
  return out;
}

int class_of_facing(double facing_deg, const LabelOptions& options) {
  const double off = std::abs(facing_deg);
  return off <= options.frontal_deg || off >= 180 - options.frontal_deg ? kFrontal : kProfile;
}

std::vector<int> label_candidates(const std::vector<Candidate>& candidates, const std::vector<TruthPerson>& people,
                                  const LabelOptions& options) {
  std::vector<int> label(candidates.size(), kNegative);
  // Pairs (distance, candidate, person) within match_m, nearest first: each person and each
  // candidate matched once.
  struct Pair {
    double d;
    size_t c, p;
  };
  std::vector<Pair> pairs;
  for (size_t c = 0; c < candidates.size(); ++c) {
    if (candidates[c].features.empty()) {
      label[c] = -1;  // no silhouette: nothing to learn from
      continue;
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t p = 0; p < people.size(); ++p) {
      const double d = (candidates[c].floor_point - people[p].floor_point).norm();
      nearest = std::min(nearest, d);
      if (d <= options.match_m) pairs.push_back({d, c, p});
    }
    if (nearest < options.negative_m) label[c] = -1;  // near someone: decided below or left out
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::vector<bool> person_taken(people.size(), false), candidate_taken(candidates.size(), false);
  for (const Pair& q : pairs) {
    if (person_taken[q.p] || candidate_taken[q.c]) continue;
    person_taken[q.p] = candidate_taken[q.c] = true;
    if (people[q.p].visible >= options.min_visible) label[q.c] = class_of_facing(people[q.p].facing_deg, options);
  }
  return label;
}

void for_each_frame(Backend& backend, const Model& model, const std::vector<SimDataset>& datasets, int frame_step,
                    const std::function<void(int, int, const std::vector<Candidate>&, const std::vector<TruthPerson>&)>& visit) {
  require(frame_step >= 1, "frame step must be at least 1");
  DensityImage density_image(backend);
  for (size_t d = 0; d < datasets.size(); ++d) {
    const SimDataset& ds = datasets[d];
    require(ds.truth.ground_plane.has_value(), ds.dir + ": the dataset's truth has no ground_plane");
    const FloorPlane& floor = *ds.truth.ground_plane;
    for (size_t i = 0; i < ds.frames.size(); i += static_cast<size_t>(frame_step)) {
      const DepthFrame depth = read_depth_png(ds.frames[i].path("depth"), ds.camera.depth.intrinsics());
      const PlanViewParams params = density_params(depth, floor, model.density);
      const cv::Mat density = density_image.compute(depth, params);
      const auto candidates = candidates_of(depth, params, density, model, false);
      visit(static_cast<int>(d), ds.frames[i].index, candidates,
            truth_people(ds.truth.frames.at(i), floor, ds.frames[i].path("depth")));
    }
  }
}

}  // namespace vkp::planview
