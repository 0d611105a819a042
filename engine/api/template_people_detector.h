// Seed 000's detector (engine/template_asc/) behind the PeopleDetector interface: stereo frames,
// the person-free views from DetectorParams::template_asc, the floor from DetectorParams::floor,
// the frame's mount (camera_to_world) or, failing both, from the person-free views' own disparity.
#pragma once
#include <memory>

#include <vkpeople/detector.hpp>

namespace vkp {

std::unique_ptr<PeopleDetector> make_template_detector(const DetectorParams& params);

}  // namespace vkp
