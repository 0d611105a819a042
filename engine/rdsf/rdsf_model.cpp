#include "engine/rdsf/rdsf_model.h"

#include <bit>
#include <cmath>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/json_text.h"
#include "engine/kernels/integral_histogram.h"
#include "engine/rdsf/rdsf_rectangles.h"

namespace vkp::rdsf {

namespace {

using nlohmann::json;
constexpr const char* kFormat = "vkpeople-rdsf";
constexpr int kVersion = 1;

[[noreturn]] void fail(const std::string& name, const std::string& what) { throw io_error(name + ": " + what); }

template <class T>
T get(const json& j, const char* key, const std::string& name) {
  if (!j.contains(key)) fail(name, std::string("missing key ") + key);
  try {
    return j[key].get<T>();
  } catch (const json::exception&) {
    fail(name, std::string("key ") + key + " has the wrong type");
  }
}

// An integer key within [lo, hi], read without wrapping (2^32 + 1 is not 1, -1 is not 65535).
int get_int(const json& j, const char* key, long long lo, long long hi, const std::string& name) {
  if (!j.contains(key)) fail(name, std::string("missing key ") + key);
  const json& v = j[key];
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  if (!v.is_number_integer()) fail(name, std::string("key ") + key + " must be an integer in " + range);
  const bool in_range = v.is_number_unsigned() ? v.get<unsigned long long>() <= static_cast<unsigned long long>(hi)
                                               : v.get<long long>() >= lo && v.get<long long>() <= hi;
  if (!in_range) fail(name, std::string("key ") + key + " must be in " + range + ", got " + v.dump());
  return static_cast<int>(v.get<long long>());
}

constexpr long long kMaxCount = 1 << 20;  // bins and table sizes: far above any model's

}  // namespace

void Model::validate(const std::string& name) const {
  try {
    binning.validate();
  } catch (const Error& e) {
    fail(name, e.what());
  }
  if (lut_bins < 2 || lut_bins > 1024) fail(name, "lut_bins must be in 2..1024");
  if (!(window_width_m > 0 && window_height_m > 0)) fail(name, "window size must be positive");
  if (!(window_top_fraction > 0 && window_top_fraction <= 1)) fail(name, "window_top_fraction must be in (0, 1]");
  if (!(occlusion_margin_m >= 0)) fail(name, "occlusion_margin_m must be >= 0");
  if (relative_bins < 0 || relative_bins > DepthBinning::kMaxBins) fail(name, "relative_bins must be in 0..64");
  if (histogram_step < 1 || histogram_step > IntegralHistogramShape::kMaxStep)
    fail(name, "histogram_step must be in 1.." + std::to_string(IntegralHistogramShape::kMaxStep));
  if (!(detection_threshold >= 0) || !std::isfinite(detection_threshold)) fail(name, "detection_threshold must be >= 0");
  for (size_t t = 0; t < weak.size(); ++t) {
    const auto& w = weak[t];
    const std::string where = "weak[" + std::to_string(t) + "]: ";
    if (w.rect_a >= kRectangles || w.rect_b >= kRectangles || w.rect_a == w.rect_b)
      fail(name, where + "rectangles must be two distinct indices below " + std::to_string(kRectangles));
    if (w.lut.size() != static_cast<size_t>(lut_bins))
      fail(name, where + "lut must hold " + std::to_string(lut_bins) + " values");
    for (float v : w.lut)
      if (!std::isfinite(v)) fail(name, where + "lut values must be finite");
    if (std::isnan(w.reject_below)) fail(name, where + "reject_below must be a number or null");
  }
}

Model read_model(const std::string& path) { return parse_model(read_file_bytes(path), path); }

Model parse_model(const std::string& json_text, const std::string& path) {
  const json j = parse_json(json_text, path);
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
    fail(path, std::string("not a ") + kFormat + " model");
  if (get_int(j, "version", 0, kMaxCount, path) != kVersion) fail(path, "unsupported model version");
  Model m;
  m.binning = {get_int(j, "bins", 1, kMaxCount, path), get<float>(j, "min_depth_m", path), get<float>(j, "bin_m", path)};
  m.lut_bins = get_int(j, "lut_bins", 1, kMaxCount, path);
  m.window_width_m = get<float>(j, "window_width_m", path);
  m.window_height_m = get<float>(j, "window_height_m", path);
  m.window_top_fraction = get<float>(j, "window_top_fraction", path);
  m.occlusion_margin_m = get<float>(j, "occlusion_margin_m", path);
  m.threshold = get<float>(j, "threshold", path);
  if (j.contains("detection_threshold")) m.detection_threshold = get<float>(j, "detection_threshold", path);
  if (j.contains("relative_bins")) m.relative_bins = get_int(j, "relative_bins", 0, kMaxCount, path);
  if (j.contains("histogram_step")) m.histogram_step = get_int(j, "histogram_step", 0, kMaxCount, path);
  if (!j.contains("weak") || !j["weak"].is_array()) fail(path, "\"weak\" must be an array");
  for (const json& w : j["weak"]) {
    WeakClassifier c;
    c.rect_a = static_cast<uint16_t>(get_int(w, "a", 0, 65535, path));
    c.rect_b = static_cast<uint16_t>(get_int(w, "b", 0, 65535, path));
    c.lut = get<std::vector<float>>(w, "lut", path);
    if (w.contains("reject_below") && !w["reject_below"].is_null()) c.reject_below = get<float>(w, "reject_below", path);
    m.weak.push_back(std::move(c));
  }
  m.validate(path);
  return m;
}

void write_model(const std::string& path, const Model& m) {
  m.validate(path);
  json j = {{"format", kFormat},          {"version", kVersion},
            {"bins", m.binning.bins},     {"min_depth_m", m.binning.min_m},
            {"bin_m", m.binning.bin_m},   {"lut_bins", m.lut_bins},
            {"window_width_m", m.window_width_m}, {"window_height_m", m.window_height_m},
            {"window_top_fraction", m.window_top_fraction}, {"occlusion_margin_m", m.occlusion_margin_m},
            {"threshold", m.threshold},   {"detection_threshold", m.detection_threshold},
            {"relative_bins", m.relative_bins}, {"histogram_step", m.histogram_step},
            {"weak", json::array()}};
  for (const auto& w : m.weak)
    j["weak"].push_back({{"a", w.rect_a},
                         {"b", w.rect_b},
                         {"lut", w.lut},
                         {"reject_below", std::isinf(w.reject_below) ? json(nullptr) : json(w.reject_below)}});
  const std::string text = j.dump(1) + "\n";
  write_file_atomically(path, text);
}

std::vector<uint32_t> pack_weak_classifiers(const Model& m) {
  std::vector<uint32_t> out;
  out.reserve(m.weak.size() * packed_stride(m.lut_bins));
  for (const auto& w : m.weak) {
    out.push_back(w.rect_a);
    out.push_back(w.rect_b);
    out.push_back(std::bit_cast<uint32_t>(w.reject_below));
    for (float v : w.lut) out.push_back(std::bit_cast<uint32_t>(v));
  }
  return out;
}

}  // namespace vkp::rdsf
