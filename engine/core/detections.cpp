#include <vkpeople/io.hpp>

#include <climits>
#include <cmath>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/json_text.h"

namespace vkp {

namespace {

using nlohmann::json;

constexpr long long kMaxImageSide = 100'000;  // as for camera files: beyond any sensor

[[noreturn]] void fail(const std::string& name, const std::string& what) { throw io_error(name + ": " + what); }

double number(const json& j, const char* key, const std::string& where, const std::string& name) {
  if (!j.contains(key) || !j[key].is_number()) fail(name, where + "\"" + key + "\" must be a number");
  return j[key].get<double>();
}

// `what` (a quoted key, or a row of one) must be an array of N numbers.
template <size_t N>
std::array<double, N> array_of(const json& a, const std::string& what, const std::string& where, const std::string& name) {
  if (!a.is_array() || a.size() != N) fail(name, where + what + " must be an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out;
  for (size_t i = 0; i < N; ++i) {
    if (!a[i].is_number()) fail(name, where + what + " must hold numbers");
    out[i] = a[i].get<double>();
  }
  return out;
}

template <size_t N>
std::array<double, N> numbers(const json& j, const char* key, const std::string& where, const std::string& name) {
  const std::string what = std::string("\"") + key + "\"";
  if (!j.contains(key)) fail(name, where + what + " must be an array of " + std::to_string(N) + " numbers");
  return array_of<N>(j[key], what, where, name);
}

// A whole number within [lo, hi], read without wrapping or overflow: 2^32 + 1 is not 1, and 1e300
// is no frame number. JSON integers, and (with whole_floats) numbers like 640.0 that writers
// print for integers.
int integer(const json& v, const char* key, bool whole_floats, long long lo, long long hi, const std::string& where,
            const std::string& name) {
  bool ok = false;
  if (v.is_number_unsigned()) {
    const unsigned long long u = v.get<unsigned long long>();
    ok = u <= static_cast<unsigned long long>(hi) && static_cast<long long>(u) >= lo;
  } else if (v.is_number_integer()) {
    ok = v.get<long long>() >= lo && v.get<long long>() <= hi;
  } else if (v.is_number_float() && whole_floats) {
    const double d = v.get<double>();
    ok = d == std::floor(d) && d >= static_cast<double>(lo) && d <= static_cast<double>(hi);
  }
  if (!ok)
    fail(name, where + "\"" + key + "\" must be " + (whole_floats ? "a whole number" : "an integer") + " in " +
                   std::to_string(lo) + ".." + std::to_string(hi));
  return static_cast<int>(v.is_number_float() ? v.get<double>() : v.get<long long>());
}

int whole_number(const json& j, const char* key, long long lo, long long hi, const std::string& where,
                 const std::string& name) {
  if (!j.contains(key)) fail(name, where + "\"" + key + "\" must be a number");
  return integer(j[key], key, true, lo, hi, where, name);
}

std::optional<int> optional_int(const json& j, const char* key, const std::string& where, const std::string& name) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  if (!j[key].is_number_integer()) fail(name, where + "\"" + key + "\" must be an integer or null");
  return integer(j[key], key, false, INT_MIN, INT_MAX, where, name);
}

DetectionSource parse_source(const json& j, const std::string& where, const std::string& name) {
  if (!j.is_object()) fail(name, where + "must be an object");
  DetectionSource s;
  s.stream = optional_int(j, "stream", where, name).value_or(0);
  if (j.contains("method") && j["method"].is_string()) s.method = j["method"].get<std::string>();
  const auto c = numbers<3>(j, "center", where, name);
  s.center = {c[0], c[1], c[2]};
  s.score = j.contains("score") ? number(j, "score", where, name) : 0.0;
  return s;
}

Detection parse_detection(const json& j, const std::string& where, const std::string& name) {
  if (!j.is_object()) fail(name, where + "a detection must be an object");
  Detection d;
  const auto c = numbers<3>(j, "center", where, name);
  d.center = {c[0], c[1], c[2]};
  d.height = j.contains("height") ? number(j, "height", where, name) : 0.0;
  if (j.contains("box")) {
    const auto b = numbers<4>(j, "box", where, name);
    d.box = {b[0], b[1], b[2], b[3]};
  }
  d.score = j.contains("score") ? number(j, "score", where, name) : 0.0;
  if (j.contains("method") && j["method"].is_string()) d.method = j["method"].get<std::string>();
  d.track_id = optional_int(j, "track_id", where, name);
  if (j.contains("velocity") && !j["velocity"].is_null()) {
    const auto v = numbers<3>(j, "velocity", where, name);
    d.velocity = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  if (j.contains("sources") && j["sources"].is_array())
    for (size_t k = 0; k < j["sources"].size(); ++k) d.sources.push_back(parse_source(j["sources"][k], where + "sources[" + std::to_string(k) + "]: ", name));
  d.id = optional_int(j, "id", where, name);
  if (j.contains("visible") && !j["visible"].is_null()) d.visible = number(j, "visible", where, name);
  if (j.contains("facing_deg") && !j["facing_deg"].is_null()) d.facing_deg = number(j, "facing_deg", where, name);
  if (j.contains("pose") && j["pose"].is_string()) d.pose = j["pose"].get<std::string>();
  return d;
}

Pose parse_pose(const json& j, const std::string& where, const std::string& name) {
  const std::string at = where + "camera_to_world: ";
  if (!j.is_object()) fail(name, at + "must be an object with rotation and translation");
  const auto t = numbers<3>(j, "translation", at, name);
  if (!j.contains("rotation") || !j["rotation"].is_array() || j["rotation"].size() != 3)
    fail(name, at + "\"rotation\" must be 3 rows of 3 numbers");
  Pose p;
  for (int r = 0; r < 3; ++r) {
    const auto v = array_of<3>(j["rotation"][r], "row " + std::to_string(r), at + "rotation: ", name);
    for (int c = 0; c < 3; ++c) p.rotation(r, c) = v[c];
  }
  p.translation = {t[0], t[1], t[2]};
  return p;
}

json pose_json(const Pose& p) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({p.rotation(r, 0), p.rotation(r, 1), p.rotation(r, 2)});
  return {{"rotation", rows}, {"translation", {p.translation.x(), p.translation.y(), p.translation.z()}}};
}

json detection_json(const Detection& d) {
  json j = {{"center", {d.center.x(), d.center.y(), d.center.z()}},
            {"height", d.height},
            {"box", {d.box.u, d.box.v, d.box.w, d.box.h}},
            {"score", d.score},
            {"method", d.method},
            {"track_id", d.track_id ? json(*d.track_id) : json(nullptr)}};
  if (d.velocity) j["velocity"] = {d.velocity->x(), d.velocity->y(), d.velocity->z()};
  for (const DetectionSource& s : d.sources)
    j["sources"].push_back({{"stream", s.stream}, {"method", s.method},
                            {"center", {s.center.x(), s.center.y(), s.center.z()}}, {"score", s.score}});
  if (d.id) j["id"] = *d.id;
  if (d.visible) j["visible"] = *d.visible;
  if (d.facing_deg) j["facing_deg"] = *d.facing_deg;
  if (!d.pose.empty()) j["pose"] = d.pose;
  return j;
}

}  // namespace

DetectionsFile parse_detections(const std::string& text, const std::string& name) {
  const json root = parse_json(text, name);
  if (!root.is_object()) fail(name, "the top level must be an object");
  DetectionsFile f;
  if (root.contains("camera") && root["camera"].is_object()) {
    const json& c = root["camera"];
    Intrinsics k;
    k.fx = number(c, "fx", "camera: ", name);
    k.fy = number(c, "fy", "camera: ", name);
    k.cx = number(c, "cx", "camera: ", name);
    k.cy = number(c, "cy", "camera: ", name);
    k.width = whole_number(c, "width", 1, kMaxImageSide, "camera: ", name);
    k.height = whole_number(c, "height", 1, kMaxImageSide, "camera: ", name);
    f.camera = k;
  }
  if (root.contains("ground_plane") && !root["ground_plane"].is_null()) {
    const auto g = numbers<4>(root, "ground_plane", "", name);
    f.ground_plane = FloorPlane{{g[0], g[1], g[2], g[3]}};
    // A zero or scaled normal would put every person at a wrong or NaN height, unsaid.
    const double n = f.ground_plane->normal().norm();
    if (!(std::abs(n - 1.0) <= 1e-3))
      fail(name, "\"ground_plane\": the normal (a, b, c) must have unit length, has " + std::to_string(n));
  }
  if (root.contains("backend") && root["backend"].is_string()) f.backend = root["backend"].get<std::string>();
  if (root.contains("timing_ms") && root["timing_ms"].is_object()) {
    const json& t = root["timing_ms"];
    f.timing_ms = TimingStats{number(t, "median", "timing_ms: ", name), number(t, "p90", "timing_ms: ", name),
                              whole_number(t, "runs", 0, INT_MAX, "timing_ms: ", name)};
  }
  if (!root.contains("frames") || !root["frames"].is_array()) fail(name, "\"frames\" must be an array");
  for (size_t i = 0; i < root["frames"].size(); ++i) {
    const json& fr = root["frames"][i];
    const std::string where = "frames[" + std::to_string(i) + "]: ";
    if (!fr.is_object()) fail(name, where + "must be an object");
    FrameDetections out;
    out.frame = fr.contains("frame") ? whole_number(fr, "frame", 0, INT_MAX, where, name) : static_cast<int>(i);
    if (fr.contains("source") && fr["source"].is_string()) out.source = fr["source"].get<std::string>();
    if (fr.contains("time_s") && !fr["time_s"].is_null()) out.time_s = number(fr, "time_s", where, name);
    if (fr.contains("camera_to_world") && !fr["camera_to_world"].is_null())
      out.camera_to_world = parse_pose(fr["camera_to_world"], where, name);
    if (!fr.contains("detections") || !fr["detections"].is_array()) fail(name, where + "\"detections\" must be an array");
    for (size_t k = 0; k < fr["detections"].size(); ++k)
      out.detections.push_back(
          parse_detection(fr["detections"][k], where + "detections[" + std::to_string(k) + "]: ", name));
    f.frames.push_back(std::move(out));
  }
  return f;
}

DetectionsFile read_detections(const std::string& path) { return parse_detections(read_file_bytes(path), path); }

std::string detections_to_json(const DetectionsFile& f, int indent) {
  json root;
  if (f.camera)
    root["camera"] = {{"fx", f.camera->fx}, {"fy", f.camera->fy}, {"cx", f.camera->cx},
                      {"cy", f.camera->cy}, {"width", f.camera->width}, {"height", f.camera->height}};
  root["ground_plane"] = f.ground_plane ? json{f.ground_plane->coeffs[0], f.ground_plane->coeffs[1],
                                               f.ground_plane->coeffs[2], f.ground_plane->coeffs[3]}
                                        : json(nullptr);
  root["backend"] = f.backend;
  const TimingStats t = f.timing_ms.value_or(TimingStats{});
  root["timing_ms"] = {{"median", t.median}, {"p90", t.p90}, {"runs", t.runs}};
  root["frames"] = json::array();
  for (const auto& fr : f.frames) {
    json dets = json::array();
    for (const auto& d : fr.detections) dets.push_back(detection_json(d));
    json frame = {{"frame", fr.frame}, {"source", fr.source}};
    if (fr.time_s) frame["time_s"] = *fr.time_s;
    if (fr.camera_to_world) frame["camera_to_world"] = pose_json(*fr.camera_to_world);
    frame["detections"] = dets;
    root["frames"].push_back(frame);
  }
  return root.dump(indent);
}

void write_detections(const std::string& path, const DetectionsFile& f) {
  const std::string text = detections_to_json(f, 1) + "\n";
  write_file_atomically(path, text);
}

}  // namespace vkp
