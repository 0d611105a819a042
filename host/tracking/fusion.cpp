#include "host/tracking/fusion.h"

#include <algorithm>
#include <tuple>

#include <Eigen/LU>

namespace vkp::tracking {

namespace {

struct Candidate {
  Measurement m;
  double height;
  int source, detection;
};

std::vector<Candidate> candidates_of(const std::vector<FusionSource>& sources) {
  std::vector<Candidate> out;
  for (size_t s = 0; s < sources.size(); ++s) {
    const FusionSource& src = sources[s];
    for (const Measurement& m : measurements_of(*src.detections, src.frame, src.noise, src.min_score, src.image)) {
      const double h = src.frame.camera_to_track.apply((*src.detections)[m.index].center).z();
      out.push_back({m, h, static_cast<int>(s), m.index});
    }
  }
  // Strongest first; ties by source and index, so the result does not depend on sort internals.
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(b.m.score, a.source, a.detection) < std::tie(a.m.score, b.source, b.detection);
  });
  return out;
}

bool has_source(const FusedDetection& f, int source) {
  return std::any_of(f.members.begin(), f.members.end(), [&](const auto& m) { return m.source == source; });
}

void join(FusedDetection& f, const Candidate& c) {
  const Eigen::Matrix2d info = f.measurement.covariance.inverse() + c.m.covariance.inverse();
  const Eigen::Vector2d weighted =
      f.measurement.covariance.inverse() * f.measurement.position + c.m.covariance.inverse() * c.m.position;
  f.measurement.covariance = info.inverse();
  f.measurement.position = f.measurement.covariance * weighted;
  const double n = static_cast<double>(f.members.size());
  f.center_height = (f.center_height * n + c.height) / (n + 1);
  f.members.push_back({c.source, c.detection});
}

}  // namespace

std::vector<FusedDetection> fuse(const std::vector<FusionSource>& sources, double gate) {
  std::vector<FusedDetection> out;
  for (const Candidate& c : candidates_of(sources)) {
    auto near = std::find_if(out.begin(), out.end(), [&](const FusedDetection& f) {
      if (has_source(f, c.source)) return false;
      const Eigen::Vector2d e = c.m.position - f.measurement.position;
      return e.dot((c.m.covariance + f.measurement.covariance).inverse() * e) <= gate;
    });
    if (near != out.end()) {
      join(*near, c);
      continue;
    }
    FusedDetection f{c.m, c.height, {{c.source, c.detection}}};
    f.measurement.index = static_cast<int>(out.size());
    out.push_back(f);
  }
  return out;
}

}  // namespace vkp::tracking
