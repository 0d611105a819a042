// Seed 002's whole detector ("stereo-thermal"): the stereo segments that pass the head-shoulder
// verification, each projected into the thermal image and kept when it covers a person's area and
// is warm there (engine/stereo_thermal/thermal_fusion.h). The thermal model
// (DetectorParams::model_path, default models/thermal.json) gives the filter bank and the fusion's
// thresholds; the frame's camera setup gives the thermal camera's pose.
#pragma once
#include <memory>

#include <vkpeople/detector.hpp>

namespace vkp {

std::unique_ptr<PeopleDetector> make_stereo_thermal_detector(const DetectorParams& params);

}  // namespace vkp
