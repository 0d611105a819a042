#include "engine/template_asc/template_model.h"

#include <set>

#include <nlohmann/json.hpp>

#include "engine/io/file_io.h"
#include "engine/io/json_fields.h"
#include "engine/io/json_text.h"

namespace vkp::tmpl {

namespace {

using nlohmann::json;
using json_fields::fail;
using json_fields::in_range;
using json_fields::integer;
using json_fields::integer_field;
using json_fields::member;
using json_fields::number;
constexpr const char* kFormat = "vkpeople-template-asc";
constexpr int kVersion = 1;

}  // namespace

void Model::validate(const std::string& name) const {
  in_range(static_cast<double>(templates.size()), 1, kMaxTemplates, "templates (count)", name);
  for (size_t t = 0; t < templates.size(); ++t)
    for (float v : templates[t].feature)
      in_range(v, 0, 1, "templates[" + std::to_string(t) + "].feature", name);
  in_range(static_cast<double>(codebook.size()), 1, kMaxCodebook, "codebook (count)", name);
  std::set<uint16_t> seen;
  for (uint16_t c : codebook) {
    in_range(c, 0, kAscCodes - 1, "codebook code", name);
    if (!seen.insert(c).second) fail(name, "codebook lists code " + std::to_string(c) + " twice");
  }
  in_range(th1, -1, 1, "th1", name);
  in_range(th2, -1, th1, "th2", name);
  in_range(template_only_th, -1, 1, "template_only_th", name);
  in_range(min_support, 1, 10000, "min_support", name);
  in_range(template_only_support, 1, 10000, "template_only_support", name);
  in_range(asc_only_support, 1, 10000, "asc_only_support", name);
  in_range(windows.person_height_m, 0.5, 3, "windows.person_height_m", name);
  in_range(windows.person_width_m, 0.1, 2, "windows.person_width_m", name);
  in_range(windows.stride_px, 1, 64, "windows.stride_px", name);
  in_range(windows.min_height_px, 4, 4096, "windows.min_height_px", name);
  in_range(windows.max_range_m, 1, 1000, "windows.max_range_m", name);
  in_range(windows.decimation, 1, 4, "windows.decimation", name);
  in_range(asc.upper_percent, 1, 100, "asc.upper_percent", name);
  in_range(asc.step_px, 1, 16, "asc.step_px", name);
  in_range(asc.edge, 0, 65535, "asc.edge", name);
  in_range(asc.min_kinds, 1, static_cast<double>(codebook.size()), "asc.min_kinds", name);
}

Model read_model(const std::string& path) { return parse_model(read_file_bytes(path), path); }

Model parse_model(const std::string& text, const std::string& name) {
  const json j = parse_json(text, name);
  json_fields::require_format(j, kFormat, kVersion, name);
  Model m;
  const json& t = member(j, "templates", name);
  if (!t.is_array() || t.empty() || t.size() > static_cast<size_t>(kMaxTemplates))
    fail(name, "templates must be an array of 1.." + std::to_string(kMaxTemplates) + " templates");
  for (size_t k = 0; k < t.size(); ++k) {
    const std::string where = "templates[" + std::to_string(k) + "]";
    PoseTemplate p;
    const json& pose = member(t[k], "pose", name);
    if (!pose.is_string()) fail(name, where + ".pose must be a string");
    p.pose = pose.get<std::string>();
    const std::vector<double> h = json_fields::numbers(member(t[k], "horizontal", name), where + ".horizontal", name);
    const std::vector<double> v = json_fields::numbers(member(t[k], "vertical", name), where + ".vertical", name);
    if (h.size() != static_cast<size_t>(kTemplateColumns) || v.size() != static_cast<size_t>(kTemplateRows))
      fail(name, where + " needs " + std::to_string(kTemplateColumns) + " horizontal and " +
                     std::to_string(kTemplateRows) + " vertical values");
    for (int i = 0; i < kTemplateColumns; ++i) p.feature[i] = static_cast<float>(h[i]);
    for (int i = 0; i < kTemplateRows; ++i) p.feature[kTemplateColumns + i] = static_cast<float>(v[i]);
    p.samples = integer_field(t[k], "samples", 0, 1LL << 31, where + ".", name);
    m.templates.push_back(p);
  }
  const json& c = member(j, "codebook", name);
  if (!c.is_array()) fail(name, "codebook must be an array of 9-bit codes");
  for (size_t k = 0; k < c.size(); ++k)
    m.codebook.push_back(
        static_cast<uint16_t>(integer(c[k], 0, kAscCodes - 1, "codebook[" + std::to_string(k) + "]", name)));
  m.th1 = number(j, "th1", name);
  m.th2 = number(j, "th2", name);
  m.template_only_th = number(j, "template_only_th", name);
  m.min_support = integer_field(j, "min_support", 1, 10000, "", name);
  const json& mask = member(j, "mask_gradients", name);
  if (!mask.is_boolean()) fail(name, "key mask_gradients must be true or false");
  m.mask_gradients = mask.get<bool>();
  m.template_only_support = integer_field(j, "template_only_support", 1, 10000, "", name);
  m.asc_only_support = integer_field(j, "asc_only_support", 1, 10000, "", name);
  const json& w = member(j, "windows", name);
  m.windows = {number(w, "person_height_m", name), number(w, "person_width_m", name),
               integer_field(w, "stride_px", 1, 64, "windows.", name),
               integer_field(w, "min_height_px", 4, 4096, "windows.", name), number(w, "max_range_m", name),
               integer_field(w, "decimation", 1, 4, "windows.", name)};
  const json& a = member(j, "asc", name);
  m.asc = {integer_field(a, "upper_percent", 1, 100, "asc.", name), integer_field(a, "step_px", 1, 16, "asc.", name),
           integer_field(a, "edge", 0, 65535, "asc.", name), integer_field(a, "min_kinds", 1, kMaxCodebook, "asc.", name)};
  m.validate(name);
  return m;
}

void write_model(const std::string& path, const Model& m) {
  m.validate(path);
  json templates = json::array();
  for (const PoseTemplate& p : m.templates)
    templates.push_back({{"pose", p.pose},
                         {"horizontal", std::vector<float>(p.feature.begin(), p.feature.begin() + kTemplateColumns)},
                         {"vertical", std::vector<float>(p.feature.begin() + kTemplateColumns, p.feature.end())},
                         {"samples", p.samples}});
  const json j = {{"format", kFormat},
                  {"version", kVersion},
                  {"templates", templates},
                  {"codebook", m.codebook},
                  {"th1", m.th1},
                  {"th2", m.th2},
                  {"template_only_th", m.template_only_th},
                  {"min_support", m.min_support},
                  {"mask_gradients", m.mask_gradients},
                  {"template_only_support", m.template_only_support},
                  {"asc_only_support", m.asc_only_support},
                  {"windows",
                   {{"person_height_m", m.windows.person_height_m},
                    {"person_width_m", m.windows.person_width_m},
                    {"stride_px", m.windows.stride_px},
                    {"min_height_px", m.windows.min_height_px},
                    {"max_range_m", m.windows.max_range_m},
                    {"decimation", m.windows.decimation}}},
                  {"asc",
                   {{"upper_percent", m.asc.upper_percent},
                    {"step_px", m.asc.step_px},
                    {"edge", m.asc.edge},
                    {"min_kinds", m.asc.min_kinds}}}};
  write_file_atomically(path, j.dump(1) + "\n");
}

}  // namespace vkp::tmpl
