#include <map>
#include <mutex>
#include <utility>

#include <vkpeople/detector.hpp>

#include "engine/api/planview_people_detector.h"
#include "engine/api/rdsf_people_detector.h"
#include "engine/api/slices_people_detector.h"
#include "engine/api/stereo_segments_people_detector.h"
#include "engine/api/stereo_thermal_people_detector.h"
#include "engine/api/template_people_detector.h"
#include "engine/core/error.h"

namespace vkp {

namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, DetectorFactory> factories;
};

// The library's own detectors are listed here rather than registering themselves from static
// initialisers, which a static library's linker drops when nothing else names their file.
Registry& registry() {
  static Registry r{{},
                    {{"rdsf", [](const DetectorParams& p) { return make_rdsf_detector(p); }},
                     {"planview", [](const DetectorParams& p) { return make_planview_detector(p); }},
                     {"slices", [](const DetectorParams& p) { return make_slices_detector(p); }},
                     {"template", [](const DetectorParams& p) { return make_template_detector(p); }},
                     {"stereo-segments", [](const DetectorParams& p) { return make_stereo_segments_detector(p); }},
                     {"stereo-thermal", [](const DetectorParams& p) { return make_stereo_thermal_detector(p); }}}};
  return r;
}

std::string names_of(const std::map<std::string, DetectorFactory>& m) {
  std::string out;
  for (const auto& [name, factory] : m) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

std::unique_ptr<PeopleDetector> PeopleDetector::create(const std::string& name, const DetectorParams& params) {
  DetectorFactory factory;
  {
    std::lock_guard lock(registry().mutex);
    const auto it = registry().factories.find(name);
    require(it != registry().factories.end(), "PeopleDetector::create: no detector named '" + name +
                                                  "' (registered: " + names_of(registry().factories) + ")");
    factory = it->second;
  }
  return factory(params);
}

std::vector<std::string> PeopleDetector::registered() {
  std::lock_guard lock(registry().mutex);
  std::vector<std::string> out;
  for (const auto& [name, factory] : registry().factories) out.push_back(name);
  return out;
}

void PeopleDetector::require_sensors(const SensorFrame& frame) const {
  std::string missing;
  for (Sensor s : required_sensors())
    if (!frame.has(s)) missing += (missing.empty() ? "" : ", ") + std::string(to_string(s));
  require(missing.empty(), (frame.source.empty() ? std::string("SensorFrame") : frame.source) + ": the " + name() +
                               " detector needs " + missing + " data, which the frame does not hold");
}

Detections PeopleDetector::detect(const SensorFrame& frame) {
  require_sensors(frame);
  if (on_device_) std::exchange(on_device_, nullptr)->fetch();
  return run_detect(frame);
}

PendingDetections PeopleDetector::submit(SensorFrame frame) {
  require_sensors(frame);
  if (on_device_) std::exchange(on_device_, nullptr)->fetch();
  on_device_ = run_submit(std::move(frame));
  return PendingDetections(on_device_);
}

namespace {

// The work of a detector that does not split it: done at submission.
class DoneJob final : public PendingDetections::Job {
 public:
  explicit DoneJob(Detections d) : detections_(std::move(d)) {}
  Detections finish() override { return std::move(detections_); }

 private:
  Detections detections_;
};

}  // namespace

void PeopleDetector::settle() noexcept {
  try {
    if (on_device_) std::exchange(on_device_, nullptr)->fetch();
  } catch (...) {
    // The error was, or will be, thrown by the frame's own wait(); nothing is left on the device.
  }
}

std::shared_ptr<PendingDetections::Job> PeopleDetector::run_submit(SensorFrame frame) {
  return std::make_shared<DoneJob>(run_detect(frame));
}

Detections PendingDetections::wait() {
  require(job_ != nullptr, "PendingDetections::wait: already waited on");
  const std::shared_ptr<Job> job = std::exchange(job_, nullptr);
  job->fetch();
  return job->finish();
}

void register_detector(const std::string& name, DetectorFactory factory) {
  require(!name.empty(), "register_detector: the name must not be empty");
  require(static_cast<bool>(factory), "register_detector: " + name + ": the factory is empty");
  std::lock_guard lock(registry().mutex);
  require(registry().factories.emplace(name, std::move(factory)).second,
          "register_detector: a detector named '" + name + "' is already registered");
}

}  // namespace vkp
