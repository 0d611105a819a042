// The fusion's thresholds eta1 and eta2 (seed 002 eqs. 64-66; "set experimentally" there), chosen
// on calibration sequences with stereo and thermal: every verified stereo segment's coverage and
// warmth once, then a grid of (eta1, eta2) scored against the truth (DESIGN.md's 0.5 m floor
// match, people at least half visible).
#pragma once
#include <ostream>
#include <vector>

#include <nlohmann/json.hpp>
#include <vkpeople/io.hpp>

#include "engine/kernels/backend.h"
#include "engine/thermal/thermal_model.h"

namespace vkp::thermal {

// The most precise (eta1, eta2) whose recall is within max_recall_loss of the verified segments'
// own, on the datasets (every frame_step-th frame).
Fusion choose_fusion(Backend& backend, const std::vector<SimDataset>& datasets, const Part& radiometric, int frame_step,
                     double max_recall_loss, nlohmann::json* report, std::ostream* log);

}  // namespace vkp::thermal
