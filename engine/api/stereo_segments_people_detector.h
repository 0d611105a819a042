// Seed 002's stereo detector (engine/stereo_segments/) behind the PeopleDetector interface:
// stereo frames, the whole view block-matched, the floor from DetectorParams::floor, the frame's
// mount (camera_to_world) or RANSAC on the frame's disparity; one detection per segment that
// passes the head-shoulder verification, scored by N_k (eq. 43).
#pragma once
#include <memory>

#include <vkpeople/detector.hpp>

namespace vkp {

std::unique_ptr<PeopleDetector> make_stereo_segments_detector(const DetectorParams& params);

}  // namespace vkp
