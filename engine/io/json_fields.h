// Reading the fields of a model file's JSON with errors that name the file and the key: the
// shared vocabulary of the model readers (engine/planview/planview_model.cpp,
// engine/slices/slices_model.cpp, engine/template_asc/template_model.cpp).
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"

namespace vkp::json_fields {

// Far above any model's arrays.
constexpr size_t kMaxNumbers = 1 << 20;

// Throws io_error "name: what".
[[noreturn]] inline void fail(const std::string& name, const std::string& what) { throw io_error(name + ": " + what); }

inline const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& name) {
  if (!j.is_object() || !j.contains(key)) fail(name, std::string("missing key ") + key);
  return j[key];
}

// A finite number.
inline double number(const nlohmann::json& j, const char* key, const std::string& name) {
  const nlohmann::json& v = member(j, key, name);
  if (!v.is_number()) fail(name, std::string("key ") + key + " must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(name, std::string("key ") + key + " must be finite");
  return d;
}

// An integer within [lo, hi], read without wrapping.
inline long long integer(const nlohmann::json& v, long long lo, long long hi, const std::string& what,
                         const std::string& name) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  if (!v.is_number_integer()) fail(name, what + " must be an integer in " + range);
  const bool ok = v.is_number_unsigned() ? v.get<unsigned long long>() <= static_cast<unsigned long long>(hi)
                                         : v.get<long long>() >= lo && v.get<long long>() <= hi;
  if (!ok) fail(name, what + " must be in " + range + ", got " + v.dump());
  return v.get<long long>();
}

// v within [lo, hi] (NaN fails), else io_error "name: field must be in [lo, hi], got v".
inline void in_range(double v, double lo, double hi, const std::string& field, const std::string& name) {
  if (!(v >= lo && v <= hi))
    fail(name, field + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                   std::to_string(v));
}

// The integer at j[key] within [lo, hi], named prefix + key in the error.
inline int integer_field(const nlohmann::json& j, const char* key, long long lo, long long hi,
                         const std::string& prefix, const std::string& name) {
  return static_cast<int>(integer(member(j, key, name), lo, hi, prefix + key, name));
}

// An array of finite numbers.
inline std::vector<double> numbers(const nlohmann::json& v, const std::string& what, const std::string& name) {
  if (!v.is_array() || v.size() > kMaxNumbers) fail(name, what + " must be an array of numbers");
  std::vector<double> out;
  out.reserve(v.size());
  for (const nlohmann::json& x : v) {
    if (!x.is_number()) fail(name, what + " must hold numbers only");
    out.push_back(x.get<double>());
    if (!std::isfinite(out.back())) fail(name, what + " must hold finite numbers");
  }
  return out;
}

// The file's "format" is `format` and its "version" `version`.
inline void require_format(const nlohmann::json& j, const char* format, int version, const std::string& name) {
  if (!j.is_object() || !j.contains("format") || j["format"] != format) fail(name, std::string("not a ") + format + " model");
  if (integer(member(j, "version", name), 0, 1 << 20, "version", name) != version) fail(name, "unsupported model version");
}

}  // namespace vkp::json_fields
