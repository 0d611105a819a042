// A stereo frame to seed 002's segments: the whole left view block-matched, the floor (given, the
// mount's, or found by RANSAC in this frame's disparity and kept while frames show none), then
// StereoSegmenter. The stereo-segments detector reports the verified segments; the thermal
// fusion takes every segment with its mask from here.
#pragma once
#include <memory>
#include <optional>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

#include "engine/stereo/block_matcher.h"
#include "engine/stereo_segments/stereo_segmenter.h"

namespace vkp::seg {

struct PipelineOptions {
  // The disparity search covers people down to this range: 16 x ceil(f B / (16 min_range)) px.
  double min_range_m = 1.0;
  SegmenterOptions segmenter;
};

struct PipelineResult {
  std::optional<FloorPlane> floor;  // nullopt: no floor known yet, nothing segmented
  FloorOrigin floor_origin = FloorOrigin::Missing;
  SegmentedFrame frame;
};

class StereoSegmentsPipeline {
 public:
  // fixed_floor: DetectorParams::floor.
  StereoSegmentsPipeline(Backend& backend, std::optional<FloorPlane> fixed_floor, const PipelineOptions& options = {});

  // Throws Error naming frame.source when it has no stereo views or rig, or their sizes differ.
  PipelineResult run(const SensorFrame& frame);
  void reset();

 private:
  void prepare(const StereoRig& rig);
  std::optional<FloorPlane> floor_for(const SensorFrame& frame, const DisparityMap& d, const StereoRig& rig,
                                      FloorOrigin& origin);

  Backend& backend_;
  std::optional<FloorPlane> fixed_floor_, found_floor_;
  PipelineOptions options_;
  std::optional<StereoRig> rig_;
  std::unique_ptr<BlockMatcher> matcher_;
  std::unique_ptr<StereoSegmenter> segmenter_;
};

}  // namespace vkp::seg
