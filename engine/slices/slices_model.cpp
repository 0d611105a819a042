#include "engine/slices/slices_model.h"

#include <nlohmann/json.hpp>

#include "engine/io/file_io.h"
#include "engine/io/json_fields.h"
#include "engine/io/json_text.h"
#include "engine/kernels/depth_slice_layout.h"

namespace vkp::slices {

namespace {

using nlohmann::json;
using json_fields::fail;
using json_fields::in_range;
using json_fields::integer;
using json_fields::integer_field;
using json_fields::member;
using json_fields::number;
constexpr const char* kFormat = "vkpeople-slices";
constexpr int kVersion = 1;

bool boolean(const json& j, const char* key, const std::string& name) {
  const json& v = member(j, key, name);
  if (!v.is_boolean()) fail(name, std::string("key ") + key + " must be true or false");
  return v.get<bool>();
}

}  // namespace

void Model::validate(const std::string& name) const {
  in_range(slices.near_m, 0.1, 100, "slices.near_m", name);
  in_range(slices.far_m, slices.near_m + 0.1, 100, "slices.far_m", name);
  in_range(slices.omega_fraction, 0, 0.5, "slices.omega_fraction", name);
  in_range(slices.max_slices, 1, kMaxSlices, "slices.max_slices", name);
  in_range(regions.min_contour_fraction, 0, 0.5, "regions.min_contour_fraction", name);
  in_range(regions.flood_codes, 0, 255, "regions.flood_codes", name);
  in_range(regions.floor_cut_m, -1, 2, "regions.floor_cut_m", name);
  in_range(regions.max_aspect, 0.05, 100, "regions.max_aspect", name);
  in_range(regions.area_a, 1, 1e9, "regions.area_a", name);
  in_range(regions.area_beta, -regions.area_a + 1, 1e9, "regions.area_beta", name);
  in_range(regions.area_decay, 0, 10, "regions.area_decay", name);
  in_range(regions.reference_focal_px, 1, 1e6, "regions.reference_focal_px", name);
  in_range(regions.min_area_fraction, 0, 1, "regions.min_area_fraction", name);
  in_range(regions.min_top_m, -10, 10, "regions.min_top_m", name);
  in_range(regions.max_top_m, regions.min_top_m, 10, "regions.max_top_m", name);
  in_range(fit.scale_a, -1e4, 1e4, "fit.scale_a", name);
  in_range(fit.scale_b, -1e4, 1e4, "fit.scale_b", name);
  in_range(fit.scale_metre, 1e-3, 1e6, "fit.scale_metre", name);
  in_range(fit.sections, 1, 64, "fit.sections", name);
  in_range(fit.iterations, 0, 1000, "fit.iterations", name);
  in_range(fit.section_m, 0.01, 10, "fit.section_m", name);
  in_range(fit.c_m, 1e-4, 1, "fit.c_m", name);
  in_range(fit.initial_step_m, 1e-4, 1, "fit.initial_step_m", name);
  in_range(fit.max_step_m, fit.initial_step_m, 10, "fit.max_step_m", name);
  in_range(max_error, 0, 1, "max_error", name);
  in_range(min_separation_m, 0, 10, "min_separation_m", name);
  in_range(max_distance_m, 0.5, 100, "max_distance_m", name);
}

Model read_model(const std::string& path) { return parse_model(read_file_bytes(path), path); }

Model parse_model(const std::string& text, const std::string& name) {
  const json j = parse_json(text, name);
  json_fields::require_format(j, kFormat, kVersion, name);
  Model m;
  const json& s = member(j, "slices", name);
  m.slices = {number(s, "near_m", name), number(s, "far_m", name), number(s, "omega_fraction", name),
              integer_field(s, "max_slices", 1, kMaxSlices, "slices.", name), boolean(s, "over_maxima", name)};
  const json& r = member(j, "regions", name);
  m.regions = {number(r, "min_contour_fraction", name),
               integer_field(r, "flood_codes", 0, 255, "regions.", name),
               boolean(r, "fixed_range", name),
               number(r, "floor_cut_m", name),
               number(r, "max_aspect", name),
               number(r, "area_a", name),
               number(r, "area_beta", name),
               number(r, "area_decay", name),
               number(r, "reference_focal_px", name),
               number(r, "min_area_fraction", name),
               number(r, "min_top_m", name),
               number(r, "max_top_m", name)};
  const json& f = member(j, "fit", name);
  m.fit = {number(f, "scale_a", name),
           number(f, "scale_b", name),
           number(f, "scale_metre", name),
           integer_field(f, "sections", 1, 64, "fit.", name),
           boolean(f, "every_peak", name),
           number(f, "section_m", name),
           integer_field(f, "iterations", 0, 1000, "fit.", name),
           number(f, "c_m", name),
           number(f, "initial_step_m", name),
           number(f, "max_step_m", name)};
  m.max_error = number(j, "max_error", name);
  m.min_separation_m = number(j, "min_separation_m", name);
  m.max_distance_m = number(j, "max_distance_m", name);
  m.validate(name);
  return m;
}

void write_model(const std::string& path, const Model& m) {
  m.validate(path);
  const json j = {
      {"format", kFormat},
      {"version", kVersion},
      {"slices",
       {{"near_m", m.slices.near_m}, {"far_m", m.slices.far_m}, {"omega_fraction", m.slices.omega_fraction},
        {"max_slices", m.slices.max_slices}, {"over_maxima", m.slices.over_maxima}}},
      {"regions",
       {{"min_contour_fraction", m.regions.min_contour_fraction}, {"flood_codes", m.regions.flood_codes},
        {"fixed_range", m.regions.fixed_range},
        {"floor_cut_m", m.regions.floor_cut_m}, {"max_aspect", m.regions.max_aspect},
        {"area_a", m.regions.area_a}, {"area_beta", m.regions.area_beta}, {"area_decay", m.regions.area_decay},
        {"reference_focal_px", m.regions.reference_focal_px}, {"min_area_fraction", m.regions.min_area_fraction},
        {"min_top_m", m.regions.min_top_m}, {"max_top_m", m.regions.max_top_m}}},
      {"fit",
       {{"scale_a", m.fit.scale_a}, {"scale_b", m.fit.scale_b}, {"scale_metre", m.fit.scale_metre},
        {"sections", m.fit.sections}, {"every_peak", m.fit.every_peak}, {"section_m", m.fit.section_m}, {"iterations", m.fit.iterations}, {"c_m", m.fit.c_m},
        {"initial_step_m", m.fit.initial_step_m}, {"max_step_m", m.fit.max_step_m}}},
      {"max_error", m.max_error},
      {"min_separation_m", m.min_separation_m},
      {"max_distance_m", m.max_distance_m}};
  write_file_atomically(path, j.dump(1) + "\n");
}

}  // namespace vkp::slices
