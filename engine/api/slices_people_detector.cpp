#include "engine/api/slices_people_detector.h"

#include "engine/api/floor_depth_detector.h"
#include "engine/api/model_file.h"
#include "engine/slices/slices_detector.h"

namespace vkp {

std::unique_ptr<PeopleDetector> make_slices_detector(const DetectorParams& params) {
  return std::make_unique<FloorDepthDetector<slices::Detector>>("slices", params, [](const DetectorParams& p) {
    return read_model_file(p, "slices", [](const std::string& path) { return slices::read_model(path); });
  });
}

}  // namespace vkp
