#include "eval/recorded_truth.h"

#include <cmath>

#include "engine/core/error.h"
#include "engine/io/json_text.h"

namespace vkp {

namespace {

using nlohmann::json;

Detection person_of(const json& p, const std::string& where) {
  require_io(p.is_object(), where + ": must be an object");
  require_io(p.contains("box") && p["box"].is_array() && p["box"].size() == 4, where + ": \"box\" must be [x, y, w, h]");
  for (const auto& v : p["box"]) require_io(v.is_number(), where + ": \"box\" must hold numbers");
  require_io(p.contains("center_depth_m") && p["center_depth_m"].is_number() && p["center_depth_m"].get<double>() > 0,
             where + ": \"center_depth_m\" must be a positive number");
  Detection d;
  d.box = {p["box"][0].get<double>(), p["box"][1].get<double>(), p["box"][2].get<double>(), p["box"][3].get<double>()};
  require_io(d.box.w > 0 && d.box.h > 0, where + ": \"box\" needs a positive width and height");
  d.center = {0, 0, p["center_depth_m"].get<double>()};
  d.score = 1;
  d.method = "truth";
  require_io(!p.contains("truncated") || p["truncated"].is_boolean(), where + ": \"truncated\" must be true or false");
  const bool truncated = p.value("truncated", false);
  d.visible = truncated ? 0.0 : 1.0;
  return d;
}

}  // namespace

bool is_recorded_truth(const std::string& json_text) {
  const json j = json::parse(json_text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("frames") || !j["frames"].is_array()) return false;
  for (const auto& f : j["frames"])
    if (!f.is_object() || !f.contains("persons")) return false;
  return !j["frames"].empty();
}

DetectionsFile parse_recorded_truth(const std::string& json_text, const std::string& name) {
  const json j = parse_json(json_text, name);
  require_io(j.is_object() && j.contains("frames") && j["frames"].is_array(), name + ": needs a \"frames\" array");
  DetectionsFile out;
  for (size_t k = 0; k < j["frames"].size(); ++k) {
    const json& f = j["frames"][k];
    const std::string where = name + ": frames[" + std::to_string(k) + "]";
    require_io(f.is_object() && f.contains("persons") && f["persons"].is_array(),
               where + ": \"persons\" must be an array");
    FrameDetections frame;
    frame.frame = static_cast<int>(k);
    require_io(!f.contains("name") || f["name"].is_string(), where + ": \"name\" must be a string");
    frame.source = f.value("name", "");
    for (size_t i = 0; i < f["persons"].size(); ++i)
      frame.detections.push_back(person_of(f["persons"][i], where + ".persons[" + std::to_string(i) + "]"));
    out.frames.push_back(std::move(frame));
  }
  return out;
}

}  // namespace vkp
