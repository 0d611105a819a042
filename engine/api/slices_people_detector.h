// Seed 003's depth-slice detector (engine/slices/) behind the PeopleDetector interface: its model
// read from DetectorParams, its floor tracked across frames.
#pragma once
#include <memory>

#include <vkpeople/detector.hpp>

namespace vkp {

std::unique_ptr<PeopleDetector> make_slices_detector(const DetectorParams& params);

}  // namespace vkp
