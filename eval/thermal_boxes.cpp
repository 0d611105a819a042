#include "eval/thermal_boxes.h"

#include <algorithm>
#include <tuple>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/io/json_text.h"
#include "eval/frame_matching.h"

namespace vkp {

namespace {

using nlohmann::json;

ImageBox box_of(const json& b, const std::string& where) {
  require_io(b.is_array() && b.size() == 4 && std::all_of(b.begin(), b.end(), [](const json& v) { return v.is_number(); }),
             where + " must be [x, y, w, h]");
  const ImageBox box{b[0].get<double>(), b[1].get<double>(), b[2].get<double>(), b[3].get<double>()};
  require_io(box.w > 0 && box.h > 0, where + " must have a positive width and height");
  return box;
}

ThermalTruthImage image_of(const json& e, const std::string& where) {
  require_io(e.is_object() && e.contains("file") && e["file"].is_string(), where + ": needs \"file\"");
  ThermalTruthImage t;
  t.file = e["file"].get<std::string>();
  if (e.contains("width") && e["width"].is_number_integer()) t.width = e["width"].get<int>();
  if (e.contains("height") && e["height"].is_number_integer()) t.height = e["height"].get<int>();
  const json persons = e.value("persons", json::array());
  require_io(persons.is_array(), where + ".persons must be an array");
  for (size_t i = 0; i < persons.size(); ++i) {
    const std::string at = where + ".persons[" + std::to_string(i) + "]";
    require_io(persons[i].is_object() && persons[i].contains("box"), at + ": needs \"box\"");
    t.people.push_back(box_of(persons[i]["box"], at + ".box"));
    require_io(!persons[i].contains("rider") || persons[i]["rider"].is_boolean(), at + ".rider must be true or false");
    const bool rider = persons[i].value("rider", false) && persons[i].contains("vehicle_box");
    t.match.push_back(rider ? box_of(persons[i]["vehicle_box"], at + ".vehicle_box") : t.people.back());
  }
  const json ignore = e.value("ignore_regions", json::array());
  require_io(ignore.is_array(), where + ".ignore_regions must be an array");
  for (size_t i = 0; i < ignore.size(); ++i) {
    const std::string at = where + ".ignore_regions[" + std::to_string(i) + "]";
    t.ignore.push_back(box_of(ignore[i].is_object() && ignore[i].contains("box") ? ignore[i]["box"] : ignore[i], at));
  }
  return t;
}

bool centred_in(const ImageBox& d, const ImageBox& region) {
  const double u = d.u + d.w / 2, v = d.v + d.h / 2;
  return u >= region.u && u < region.u + region.w && v >= region.v && v < region.v + region.h;
}

}  // namespace

std::vector<ThermalTruthImage> read_thermal_truth(const std::string& path) {
  const json j = read_json_file(path);
  require_io(j.is_object() && j.contains("images") && j["images"].is_array(), path + ": needs an \"images\" array");
  std::vector<ThermalTruthImage> out;
  for (size_t i = 0; i < j["images"].size(); ++i)
    out.push_back(image_of(j["images"][i], path + ": images[" + std::to_string(i) + "]"));
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.file < b.file; });
  return out;
}

std::vector<ThermalTruthImage> fold_of(std::vector<ThermalTruthImage> images, int k, int n, bool keep) {
  require(n >= 1 && k >= 0 && k < n, "fold: k must be in 0..n-1 and n >= 1");
  std::vector<ThermalTruthImage> out;
  for (size_t j = 0; j < images.size(); ++j)
    if ((static_cast<int>(j % static_cast<size_t>(n)) == k) == keep) out.push_back(std::move(images[j]));
  return out;
}

double BoxScore::precision() const {
  const int n = true_positives + false_positives;
  return n > 0 ? static_cast<double>(true_positives) / n : 1.0;
}
double BoxScore::recall() const {
  const int n = true_positives + misses;
  return n > 0 ? static_cast<double>(true_positives) / n : 1.0;
}
double BoxScore::f1() const {
  const double p = precision(), r = recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}
BoxScore& BoxScore::operator+=(const BoxScore& o) {
  true_positives += o.true_positives, false_positives += o.false_positives, misses += o.misses;
  return *this;
}

BoxScore score_boxes(const std::vector<ImageBox>& detections, const ThermalTruthImage& truth, double min_iou) {
  std::vector<ImageBox> kept;
  for (const ImageBox& d : detections)
    if (std::none_of(truth.ignore.begin(), truth.ignore.end(), [&](const ImageBox& r) { return centred_in(d, r); }))
      kept.push_back(d);
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t i = 0; i < kept.size(); ++i)
    for (size_t t = 0; t < truth.match.size(); ++t)
      if (const double iou = box_iou(kept[i], truth.match[t]); iou >= min_iou) pairs.push_back({iou, i, t});
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
  std::vector<bool> used_d(kept.size(), false), used_t(truth.match.size(), false);
  BoxScore s;
  for (const auto& [iou, i, t] : pairs) {
    if (used_d[i] || used_t[t]) continue;
    used_d[i] = used_t[t] = true;
    ++s.true_positives;
  }
  s.false_positives = static_cast<int>(kept.size()) - s.true_positives;
  s.misses = static_cast<int>(truth.match.size()) - s.true_positives;
  return s;
}

}  // namespace vkp
