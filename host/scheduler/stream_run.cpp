#include "host/scheduler/stream_run.h"

#include <string>

#include "engine/core/error.h"
#include "engine/core/log.h"

namespace vkp::scheduler {

namespace {

std::vector<std::unique_ptr<PeopleDetector>> make_detectors(const SchedulerOptions& o,
                                                            std::vector<std::shared_ptr<Backend>>& backends) {
  require(!o.methods.empty(), "SchedulerOptions::methods: no detector named");
  std::vector<std::unique_ptr<PeopleDetector>> out;
  require(o.weak_fraction >= 0 && o.weak_fraction < 1, "SchedulerOptions::weak_fraction: must be in [0, 1)");
  for (const std::string& m : o.methods) {
    DetectorParams p = o.detector;
    p.backend = o.make_backend ? o.make_backend() : create_backend(BackendKind::Auto).backend;
    backends.push_back(p.backend);
    out.push_back(PeopleDetector::create(m, p));
    if (o.weak_fraction > 0) {
      p.min_score = o.weak_fraction * out.back()->detection_threshold();
      out.back() = PeopleDetector::create(m, p);
    }
  }
  return out;
}

}  // namespace

StreamRun::StreamRun(int id, const StreamSpec& spec, const SchedulerOptions& options, StageTelemetry& telemetry)
    : id_(id), spec_(spec), options_(options), telemetry_(telemetry), source_(spec.input, spec.camera),
      detectors_(make_detectors(options, backends_)), loaded_(static_cast<size_t>(options.in_flight)),
      detected_(static_cast<size_t>(options.in_flight)) {
  require(options.in_flight >= 1, "SchedulerOptions::in_flight: must be at least 1");
}

StreamRun::~StreamRun() { stop(); }

void StreamRun::start() {
  loader_ = std::thread([this] { load_all(); });
  lane_ = std::thread([this] { detect_all(); });
}

void StreamRun::stop() {
  loaded_.abort();
  detected_.abort();
  if (loader_.joinable()) loader_.join();
  if (lane_.joinable()) lane_.join();
}

BackendUsage StreamRun::usage() const {
  std::lock_guard lock(backends_mutex_);
  BackendUsage sum;
  for (const auto& b : backends_) sum += b->usage();
  return sum;
}

std::string StreamRun::backend_description() const {
  std::lock_guard lock(backends_mutex_);
  return detectors_.front()->backend().description;
}

double StreamRun::detection_threshold() const {
  std::lock_guard lock(backends_mutex_);
  return detectors_.front()->detection_threshold();
}

void StreamRun::fail(std::exception_ptr e) {
  {
    std::lock_guard lock(error_mutex_);
    if (!error_) error_ = e;
  }
  loaded_.abort();
  detected_.abort();
}

std::optional<DetectedFrame> StreamRun::next() {
  std::optional<DetectedFrame> f = detected_.pop();
  if (!f) {
    stop();
    std::lock_guard lock(error_mutex_);
    if (error_) std::rethrow_exception(error_);
  }
  return f;
}

void StreamRun::load_all() {
  try {
    for (size_t i = 0; i < source_.size(); ++i) {
      const Clock::time_point t0 = Clock::now();
      Loaded l{{}, source_.load_frame(i)};
      l.meta.stream = id_;
      l.meta.number = source_.frame_number(i);
      l.meta.name = source_.name(i);
      const std::optional<double> t = source_.time_s(i);
      const std::optional<double>& fps = options_.tracking.fps;
      require(t || (fps && *fps > 0), spec_.input + ": frame " + std::to_string(l.meta.number) +
                                          " has no time; give the frame rate (TrackingOptions::fps)");
      l.meta.time_s = t ? *t : l.meta.number / *fps;
      l.frame.timestamp_s = l.meta.time_s;
      l.meta.camera_to_world = l.frame.camera.camera_to_world;
      if (l.frame.depth) l.meta.depth = std::make_shared<const DepthFrame>(*l.frame.depth);
      l.meta.loaded_at = t0;
      telemetry_.record("load", ms_since(t0));
      if (spec_.live) {
        const std::optional<size_t> dropped = loaded_.push_dropping_oldest(std::move(l));
        if (!dropped) return;  // stopped
        dropped_ += *dropped;
      } else if (!loaded_.push(std::move(l))) {
        return;  // stopped
      }
    }
    loaded_.close();
  } catch (...) {
    fail(std::current_exception());
  }
}

StreamRun::InFlight StreamRun::submit(Loaded l) {
  const Clock::time_point t0 = Clock::now();
  InFlight f{std::move(l.meta), {}};
  for (size_t m = 0; m < detectors_.size(); ++m)
    f.pending.push_back(detectors_[m]->submit(m + 1 == detectors_.size() ? std::move(l.frame) : l.frame));
  telemetry_.record("detect_submit", ms_since(t0));
  return f;
}

bool StreamRun::finish(InFlight f) {
  const Clock::time_point t0 = Clock::now();
  for (PendingDetections& p : f.pending) {
    f.meta.by_method.push_back(p.wait());
    for (const KernelTime& k : f.meta.by_method.back().kernel_times) telemetry_.add_device_ms(k.ms);
  }
  telemetry_.record("detect_finish", ms_since(t0));
  return detected_.push(std::move(f.meta));
}

// Frame i is submitted before frame i-1 is finished, so that i-1's host work runs while the
// device works on i; with in_flight 1 each frame is finished before the next is submitted.
void StreamRun::detect_all() {
  try {
    std::optional<InFlight> previous;
    int resets_in_a_row = 0;
    while (std::optional<Loaded> l = loaded_.pop()) {
      const int number = l->meta.number;
      try {
        InFlight current = submit(std::move(*l));
        const bool finishes = previous || options_.in_flight == 1;
        if (previous && !finish(std::move(*std::exchange(previous, std::nullopt)))) return;  // stopped
        if (options_.in_flight > 1) previous = std::move(current);
        else if (!finish(std::move(current))) return;
        if (finishes) resets_in_a_row = 0;  // a frame got through
      } catch (const Error& e) {
        if (e.code() != ErrorCode::DeviceLost || ++resets_in_a_row > kMaxResetsInARow) throw;
        const size_t lost = previous ? 2 : 1;
        previous.reset();
        recreate_detectors(e, number, lost);
      }
    }
    if (previous) finish(std::move(*previous));
    detected_.close();
  } catch (...) {
    fail(std::current_exception());
  }
}

// The frames on the lost device are given up; the stream goes on from the next frame on a new
// backend with new detectors (their floor trackers start again too).
void StreamRun::recreate_detectors(const Error& e, int frame, size_t lost) {
  log_message(LogLevel::Warning, spec_.input + ": frame " + std::to_string(frame) + ": " + e.what() +
                                     "; the backend is made again and the stream goes on from the next frame");
  std::vector<std::shared_ptr<Backend>> backends;
  auto detectors = make_detectors(options_, backends);
  std::lock_guard lock(backends_mutex_);
  detectors_ = std::move(detectors);
  backends_ = std::move(backends);
  device_resets_ += 1;
  frames_lost_ += lost;
}

}  // namespace vkp::scheduler
