#include "engine/planview/planview_model.h"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/json_fields.h"
#include "engine/io/json_text.h"

namespace vkp::planview {

namespace {

using nlohmann::json;
using json_fields::fail;
using json_fields::integer;
using json_fields::member;
using json_fields::number;
using json_fields::numbers;
constexpr size_t kMaxVectors = json_fields::kMaxNumbers;
constexpr const char* kFormat = "vkpeople-planview";
constexpr int kVersion = 1;
constexpr int kClasses = 3;

Svm parse_svm(const json& j, const std::string& name) {
  Svm s;
  if (member(j, "kernel", name) != "rbf") fail(name, "svm.kernel must be \"rbf\"");
  s.gamma = number(j, "gamma", name);
  const json& sv = member(j, "support_vectors", name);
  if (!sv.is_array() || sv.size() > kMaxVectors) fail(name, "svm.support_vectors must be an array");
  for (const json& v : sv) s.support_vectors.push_back(numbers(v, "svm.support_vectors[]", name));
  const json& df = member(j, "decisions", name);
  if (!df.is_array() || df.size() > kMaxVectors) fail(name, "svm.decisions must be an array");
  for (const json& d : df) {
    DecisionFunction f;
    const json& c = member(d, "classes", name);
    if (!c.is_array() || c.size() != 2) fail(name, "svm.decisions[].classes must be two class indices");
    for (int k = 0; k < 2; ++k) f.classes[k] = static_cast<int>(integer(c[static_cast<size_t>(k)], 0, kClasses - 1, "svm.decisions[].classes[]", name));
    f.rho = number(d, "rho", name);
    f.alpha = numbers(member(d, "alpha", name), "svm.decisions[].alpha", name);
    const json& idx = member(d, "index", name);
    if (!idx.is_array() || idx.size() > kMaxVectors) fail(name, "svm.decisions[].index must be an array");
    for (const json& i : idx)
      f.index.push_back(static_cast<int>(integer(i, 0, static_cast<long long>(kMaxVectors), "svm.decisions[].index[]", name)));
    s.decisions.push_back(std::move(f));
  }
  return s;
}

json svm_json(const Svm& s) {
  json df = json::array();
  for (const auto& f : s.decisions)
    df.push_back({{"classes", {f.classes[0], f.classes[1]}}, {"rho", f.rho}, {"alpha", f.alpha}, {"index", f.index}});
  return {{"kernel", "rbf"}, {"gamma", s.gamma}, {"support_vectors", s.support_vectors}, {"decisions", df}};
}

}  // namespace

const char* class_name(int c) {
  switch (c) {
    case kNegative: return "negative";
    case kFrontal: return "frontal";
    case kProfile: return "profile";
    default: return "?";
  }
}

double Svm::decision(const DecisionFunction& f, const std::vector<double>& x) const {
  double sum = -f.rho;
  for (size_t k = 0; k < f.alpha.size(); ++k) {
    const std::vector<double>& v = support_vectors[static_cast<size_t>(f.index[k])];
    double d2 = 0;
    for (size_t i = 0; i < x.size(); ++i) d2 += (x[i] - v[i]) * (x[i] - v[i]);
    sum += f.alpha[k] * std::exp(-gamma * d2);
  }
  return sum;
}

std::vector<double> Model::scaled(const std::vector<double>& f) const {
  std::vector<double> out(f.size());
  for (size_t i = 0; i < f.size(); ++i) {
    const double range = scale_max[i] - scale_min[i];
    out[i] = range > 0 ? -1.0 + 2.0 * (f[i] - scale_min[i]) / range : 0.0;
  }
  return out;
}

int Model::classify(const std::vector<double>& x) const {
  int votes[kClasses] = {0, 0, 0};
  for (const auto& f : svm.decisions) ++votes[svm.decision(f, x) > 0 ? f.classes[0] : f.classes[1]];
  int best = 0;
  for (int c = 1; c < kClasses; ++c)
    if (votes[c] > votes[best]) best = c;
  return best;
}

double Model::person_score(const std::vector<double>& x, int* person_class) const {
  double best = -std::numeric_limits<double>::infinity();
  int best_class = kFrontal;
  for (const auto& f : svm.decisions) {
    if (f.classes[0] != kNegative) continue;  // pairs are stored lower class first
    const double s = -svm.decision(f, x);
    if (s > best) best = s, best_class = f.classes[1];
  }
  if (person_class != nullptr) *person_class = best_class;
  return best;
}

void Model::validate(const std::string& name) const {
  const auto positive = [&](double v, const char* what) {
    if (!(std::isfinite(v) && v > 0)) fail(name, std::string(what) + " must be a positive number");
  };
  positive(density.cell_m, "density.cell_m");
  if (density.cell_m < 0.005 || density.cell_m > 1) fail(name, "density.cell_m must be 0.005..1 m");
  if (!(density.min_height_m < density.max_height_m)) fail(name, "density: min_height_m must be below max_height_m");
  positive(density.max_depth_m, "density.max_depth_m");
  if (density.max_depth_m > 100) fail(name, "density.max_depth_m must be at most 100 m");
  positive(blobs.threshold_m2, "blobs.threshold_m2");
  if (!(blobs.min_mass_m2 >= 0)) fail(name, "blobs.min_mass_m2 must be >= 0");
  positive(blobs.max_width_m, "blobs.max_width_m");
  positive(blobs.split_width_m, "blobs.split_width_m");
  if (!(blobs.valley_ratio > 0 && blobs.valley_ratio <= 1)) fail(name, "blobs.valley_ratio must be in (0, 1]");
  positive(blobs.min_part_m, "blobs.min_part_m");
  positive(silhouette.shape_height_m, "silhouette.shape_height_m");
  positive(silhouette.min_pixel_m, "silhouette.min_pixel_m");
  if (silhouette.min_pixel_m < 0.001) fail(name, "silhouette.min_pixel_m must be at least 0.001 m");
  if (silhouette.min_pixels < 1 || silhouette.min_pixels > 1000000) fail(name, "silhouette.min_pixels must be 1..1000000");
  if (contour_samples < 4 || contour_samples > 1024 || contour_samples % 2 != 0)
    fail(name, "contour_samples must be even and 4..1024");
  const size_t n = static_cast<size_t>(features());
  if (scale_min.size() != n || scale_max.size() != n)
    fail(name, "scale.min and scale.max must hold " + std::to_string(n) + " numbers (contour_samples / 2)");
  positive(svm.gamma, "svm.gamma");
  for (const auto& v : svm.support_vectors)
    if (v.size() != n) fail(name, "every support vector must hold " + std::to_string(n) + " numbers");
  if (svm.decisions.size() != 3) fail(name, "svm.decisions must hold the 3 pairs of the 3 classes");
  bool seen[kClasses][kClasses] = {};
  for (const auto& f : svm.decisions) {
    if (f.classes[0] >= f.classes[1]) fail(name, "svm.decisions[].classes must be two classes, lower first");
    if (seen[f.classes[0]][f.classes[1]]) fail(name, "svm.decisions holds a pair of classes twice");
    seen[f.classes[0]][f.classes[1]] = true;
    if (f.alpha.size() != f.index.size()) fail(name, "svm.decisions[]: alpha and index must have the same length");
    for (int i : f.index)
      if (i < 0 || static_cast<size_t>(i) >= svm.support_vectors.size())
        fail(name, "svm.decisions[].index " + std::to_string(i) + " is not a support vector");
  }
  if (!std::isfinite(detection_threshold)) fail(name, "detection_threshold must be finite");
}

Model read_model(const std::string& path) { return parse_model(read_file_bytes(path), path); }

Model parse_model(const std::string& text, const std::string& name) {
  const json j = parse_json(text, name);
  json_fields::require_format(j, kFormat, kVersion, name);
  Model m;
  const json& d = member(j, "density", name);
  m.density = {number(d, "cell_m", name), number(d, "min_height_m", name), number(d, "max_height_m", name),
               number(d, "max_depth_m", name)};
  const json& b = member(j, "blobs", name);
  m.blobs = {number(b, "threshold_m2", name), number(b, "min_mass_m2", name), number(b, "max_width_m", name),
             number(b, "split_width_m", name), number(b, "valley_ratio", name), number(b, "min_part_m", name)};
  const json& s = member(j, "silhouette", name);
  m.silhouette = {number(s, "shape_height_m", name), number(s, "min_pixel_m", name),
                  static_cast<int>(integer(member(s, "min_pixels", name), 1, 1000000, "silhouette.min_pixels", name))};
  m.contour_samples = static_cast<int>(integer(member(j, "contour_samples", name), 4, 1024, "contour_samples", name));
  const json& sc = member(j, "scale", name);
  m.scale_min = numbers(member(sc, "min", name), "scale.min", name);
  m.scale_max = numbers(member(sc, "max", name), "scale.max", name);
  m.svm = parse_svm(member(j, "svm", name), name);
  m.detection_threshold = number(j, "detection_threshold", name);
  m.validate(name);
  return m;
}

void write_model(const std::string& path, const Model& m) {
  m.validate(path);
  const json j = {
      {"format", kFormat},
      {"version", kVersion},
      {"classes", {class_name(0), class_name(1), class_name(2)}},
      {"density",
       {{"cell_m", m.density.cell_m}, {"min_height_m", m.density.min_height_m},
        {"max_height_m", m.density.max_height_m}, {"max_depth_m", m.density.max_depth_m}}},
      {"blobs",
       {{"threshold_m2", m.blobs.threshold_m2}, {"min_mass_m2", m.blobs.min_mass_m2},
        {"max_width_m", m.blobs.max_width_m}, {"split_width_m", m.blobs.split_width_m},
        {"valley_ratio", m.blobs.valley_ratio}, {"min_part_m", m.blobs.min_part_m}}},
      {"silhouette",
       {{"shape_height_m", m.silhouette.shape_height_m}, {"min_pixel_m", m.silhouette.min_pixel_m},
        {"min_pixels", m.silhouette.min_pixels}}},
      {"contour_samples", m.contour_samples},
      {"scale", {{"min", m.scale_min}, {"max", m.scale_max}}},
      {"svm", svm_json(m.svm)},
      {"detection_threshold", m.detection_threshold}};
  write_file_atomically(path, j.dump(1) + "\n");
}

}  // namespace vkp::planview
