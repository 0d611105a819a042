#include "engine/api/planview_people_detector.h"

#include "engine/api/floor_depth_detector.h"
#include "engine/api/model_file.h"
#include "engine/planview/planview_detector.h"

namespace vkp {

std::unique_ptr<PeopleDetector> make_planview_detector(const DetectorParams& params) {
  return std::make_unique<FloorDepthDetector<planview::Detector>>("planview", params, [](const DetectorParams& p) {
    return read_model_file(p, "planview", [](const std::string& path) { return planview::read_model(path); });
  });
}

}  // namespace vkp
