// The RDSF detector (engine/rdsf/) behind the PeopleDetector interface: its model read from
// DetectorParams, its floor tracked across frames, its windows reported on request.
#pragma once
#include <memory>

#include <vkpeople/detector.hpp>

namespace vkp {

std::unique_ptr<PeopleDetector> make_rdsf_detector(const DetectorParams& params);

}  // namespace vkp
