// Detections of one time step from several sources (streams, methods) as one set: detections of
// different sources that lie within a Mahalanobis gate of each other on the floor are the same
// person, fused by their inverse covariances (a sensor that measures well counts for more), and
// each fused detection links back to the detections it came from.
#pragma once
#include <vector>

#include <vkpeople/detections.hpp>

#include "host/tracking/track_frame.h"

namespace vkp::tracking {

// One source's detections at this time step, where its camera was, and how well it measures.
struct FusionSource {
  const std::vector<Detection>* detections = nullptr;
  TrackFrame frame;
  MeasurementNoise noise;
  double min_score = 0;
  const DepthFrame* image = nullptr;  // the detections' frame, for their colour (where it has any)
};

struct FusedDetection {
  Measurement measurement;   // in the tracking frame; index = its position in the result
  double center_height = 0;  // the members' mean centre height above the floor, metres
  struct Member {
    int source = 0, detection = 0;
  };
  std::vector<Member> members;  // the strongest first
};

// Greedy, strongest detection first: each joins the first fused detection that has no member of
// its own source and lies within `gate` (squared Mahalanobis distance under both covariances),
// else starts one. The fused score is the strongest member's.
std::vector<FusedDetection> fuse(const std::vector<FusionSource>& sources, double gate = 9.21);

}  // namespace vkp::tracking
