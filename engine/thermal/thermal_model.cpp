#include "engine/thermal/thermal_model.h"

#include <nlohmann/json.hpp>

#include "engine/io/file_io.h"
#include "engine/io/json_fields.h"
#include "engine/io/json_text.h"

namespace vkp::thermal {

namespace {

using nlohmann::json;
using json_fields::fail;
using json_fields::in_range;
using json_fields::integer_field;
using json_fields::member;
using json_fields::number;
constexpr const char* kFormat = "vkpeople-thermal";
constexpr int kVersion = 1;

void validate_part(const Part& p, const std::string& where, const std::string& name) {
  in_range(static_cast<double>(p.bank.size()), 1, kMaxThermalFilters, where + ".bank (count)", name);
  for (size_t k = 0; k < p.bank.size(); ++k) {
    const ThermalFilter& f = p.bank[k];
    const std::string at = where + ".bank[" + std::to_string(k) + "].";
    in_range(f.mean, 0, 65535, at + "mean", name);
    in_range(f.spread, 1e-3, 65535, at + "spread", name);
    in_range(f.low, 0, 255, at + "low", name);
    in_range(f.high, f.low, 255, at + "high", name);
  }
  const BlobRules& r = p.rules;
  in_range(r.threshold, 0, 255, where + ".rules.threshold", name);
  in_range(r.grow, 0, r.threshold, where + ".rules.grow", name);
  in_range(r.close_px, 0, 32, where + ".rules.close_px", name);
  in_range(r.min_height, 0, 1, where + ".rules.min_height", name);
  in_range(r.min_aspect, 0.1, 20, where + ".rules.min_aspect", name);
  in_range(r.max_aspect, r.min_aspect, 20, where + ".rules.max_aspect", name);
  in_range(r.min_fill, 0, 1, where + ".rules.min_fill", name);
  in_range(r.max_fill, r.min_fill, 1, where + ".rules.max_fill", name);
  in_range(r.max_width_ratio, 0.05, 10, where + ".rules.max_width_ratio", name);
  in_range(r.split_valley, 0, 1, where + ".rules.split_valley", name);
}

Part parse_part(const json& j, const std::string& where, const std::string& name) {
  Part p;
  const json& bank = member(j, "bank", name);
  if (!bank.is_array() || bank.empty() || bank.size() > static_cast<size_t>(kMaxThermalFilters))
    fail(name, where + ".bank must be an array of 1.." + std::to_string(kMaxThermalFilters) + " filters");
  for (size_t k = 0; k < bank.size(); ++k) {
    // Each value range-checked as a double, before narrowing to the kernel's float.
    const std::string at = where + ".bank[" + std::to_string(k) + "].";
    const auto value = [&](const char* key, double hi) {
      if (!bank[k].is_object() || !bank[k].contains(key)) fail(name, at + key + " is missing");
      const double v = number(bank[k], key, name);
      in_range(v, 0, hi, at + key, name);
      return static_cast<float>(v);
    };
    p.bank.push_back({value("mean", 65535), value("spread", 65535), value("low", 255), value("high", 255)});
  }
  const json& r = member(j, "rules", name);
  p.rules = {number(r, "threshold", name),      number(r, "grow", name), integer_field(r, "close_px", 0, 32, where + ".rules.", name),
             number(r, "min_height", name),     number(r, "min_aspect", name),
             number(r, "max_aspect", name),     number(r, "min_fill", name), number(r, "max_fill", name),
             number(r, "max_width_ratio", name), number(r, "split_valley", name)};
  return p;
}

json part_json(const Part& p) {
  json bank = json::array();
  for (const ThermalFilter& f : p.bank)
    bank.push_back({{"mean", f.mean}, {"spread", f.spread}, {"low", f.low}, {"high", f.high}});
  const BlobRules& r = p.rules;
  return {{"bank", bank},
          {"rules",
           {{"threshold", r.threshold},
            {"grow", r.grow},
            {"close_px", r.close_px},
            {"min_height", r.min_height},
            {"min_aspect", r.min_aspect},
            {"max_aspect", r.max_aspect},
            {"min_fill", r.min_fill},
            {"max_fill", r.max_fill},
            {"max_width_ratio", r.max_width_ratio},
            {"split_valley", r.split_valley}}}};
}

}  // namespace

void Model::validate(const std::string& name) const {
  if (!radiometric && !intensity) fail(name, "needs a radiometric or an intensity part");
  if (radiometric) validate_part(*radiometric, "radiometric", name);
  if (intensity) validate_part(*intensity, "intensity", name);
  if (fusion) {
    in_range(fusion->eta1, 0, 10, "fusion.eta1", name);
    in_range(fusion->eta2, 0, 1, "fusion.eta2", name);
  }
}

const Part& Model::part_for(bool radiometric_image, const std::string& name) const {
  const std::optional<Part>& p = radiometric_image ? radiometric : intensity;
  if (!p)
    throw Error(name + ": the thermal model has no " + (radiometric_image ? "radiometric" : "intensity") +
                " part for this " + (radiometric_image ? "radiometric" : "non-radiometric") + " image");
  return *p;
}

Model read_model(const std::string& path) { return parse_model(read_file_bytes(path), path); }

Model parse_model(const std::string& text, const std::string& name) {
  const json j = parse_json(text, name);
  json_fields::require_format(j, kFormat, kVersion, name);
  Model m;
  if (j.contains("radiometric")) m.radiometric = parse_part(j["radiometric"], "radiometric", name);
  if (j.contains("intensity")) m.intensity = parse_part(j["intensity"], "intensity", name);
  if (j.contains("fusion")) m.fusion = Fusion{number(j["fusion"], "eta1", name), number(j["fusion"], "eta2", name)};
  if (j.contains("trained_on") && j["trained_on"].is_string()) m.trained_on = j["trained_on"].get<std::string>();
  m.validate(name);
  return m;
}

void write_model(const std::string& path, const Model& m) {
  m.validate(path);
  json j = {{"format", kFormat}, {"version", kVersion}, {"trained_on", m.trained_on}};
  if (m.radiometric) j["radiometric"] = part_json(*m.radiometric);
  if (m.intensity) j["intensity"] = part_json(*m.intensity);
  if (m.fusion) j["fusion"] = {{"eta1", m.fusion->eta1}, {"eta2", m.fusion->eta2}};
  write_file_atomically(path, j.dump(1) + "\n");
}

}  // namespace vkp::thermal
