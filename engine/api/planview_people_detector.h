// Seed 004's plan-view detector (engine/planview/) behind the PeopleDetector interface: its model
// read from DetectorParams, its floor tracked across frames.
#pragma once
#include <memory>

#include <vkpeople/detector.hpp>

namespace vkp {

std::unique_ptr<PeopleDetector> make_planview_detector(const DetectorParams& params);

}  // namespace vkp
