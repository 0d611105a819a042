#include "host/scheduler/scheduler.h"

#include <algorithm>
#include <map>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "host/scheduler/stage_telemetry.h"
#include "host/scheduler/process_usage.h"
#include "host/scheduler/stream_run.h"
#include "host/tracking/depth_occlusion.h"
#include "host/tracking/fusion.h"

namespace vkp::scheduler {

namespace {

// A stream's detected frames in time order: frames are held until the stream has shown one at
// least reorder_window_s newer (or ended), and one older than a frame already released is late.
class TimeOrder {
 public:
  TimeOrder(StreamRun& run, std::string input, double window_s)
      : run_(run), input_(std::move(input)), window_s_(window_s) {}

  // The earliest held frame's time once the window allows its release; nullopt when none is left.
  std::optional<double> head() {
    while (!ended_ && (held_.empty() || newest_ - held_.begin()->first < window_s_)) {
      std::optional<DetectedFrame> f = run_.next();
      if (!f) {
        ended_ = true;
        break;
      }
      if (released_ && f->time_s < *released_) {
        ++late_;
        log_message(LogLevel::Warning, input_ + ": " + f->name + ": arrived " + std::to_string(*released_ - f->time_s) +
                                           " s after a later frame, outside the reordering window; not tracked");
        continue;
      }
      newest_ = std::max(newest_, f->time_s);
      held_.emplace(f->time_s, std::move(*f));
    }
    if (held_.empty()) return std::nullopt;
    return held_.begin()->first;
  }

  DetectedFrame take() {
    DetectedFrame f = std::move(held_.begin()->second);
    held_.erase(held_.begin());
    released_ = f.time_s;
    return f;
  }

  size_t late() const { return late_; }

 private:
  StreamRun& run_;
  std::string input_;
  double window_s_;
  std::multimap<double, DetectedFrame> held_;  // equal times keep their arrival order
  double newest_ = -1e300;
  std::optional<double> released_;
  bool ended_ = false;
  size_t late_ = 0;
};

// Where a stream's camera was in the tracking frame at one of its frames: its pose where it has
// one, else the floor its detector found; nullopt when it has neither (nothing was detected).
std::optional<tracking::TrackFrame> track_frame(const DetectedFrame& f) {
  if (f.camera_to_world) return tracking::TrackFrame{*f.camera_to_world};
  for (const Detections& d : f.by_method)
    if (d.floor_origin != FloorOrigin::Missing) return tracking::track_frame_of(std::nullopt, d.floor, f.name);
  return std::nullopt;
}

class StepTracker {
 public:
  StepTracker(const SchedulerOptions& o, bool world) : options_(o), world_(world), tracker_(o.tracking) {}

  // The frames of one time step at time t, the earliest of theirs; `number` is the output frame's
  // number where the output is the world frame.
  FrameDetections step(double t, int number, const std::vector<DetectedFrame>& frames) {
    std::vector<tracking::FusionSource> sources;
    std::vector<int> stream_of_source;
    std::vector<std::pair<const DetectedFrame*, tracking::TrackFrame>> views;
    for (const DetectedFrame& f : frames) {
      const auto tf = track_frame(f);
      if (!tf) continue;
      views.emplace_back(&f, *tf);
      for (const Detections& d : f.by_method) {
        sources.push_back({&d.people, *tf, options_.tracking.noise, tracker_.min_score(),
                           f.depth && f.depth->has_rgb() ? f.depth.get() : nullptr});
        stream_of_source.push_back(f.stream);
      }
    }
    const auto fused = tracking::fuse(sources, options_.tracking.fusion_gate);
    std::vector<tracking::Measurement> z;
    for (const auto& f : fused) z.push_back(f.measurement);
    // Hidden from every camera that has depth; with none, nothing is known to be hidden.
    const auto hidden = [&](const Eigen::Vector2d& p) {
      bool any = false;
      for (const auto& [f, tf] : views) {
        if (!f->depth) continue;
        if (!tracking::hidden_from(*f->depth, tf, p)) return false;
        any = true;
      }
      return any;
    };
    const auto reports = tracker_.step(t, z, hidden);
    const tracking::TrackFrame out_frame = world_ || views.empty() ? tracking::TrackFrame{} : views.front().second;
    FrameDetections out{world_ ? number : frames.front().number, frames.front().name, {}, t, std::nullopt};
    if (!world_) out.camera_to_world = frames.front().camera_to_world;
    out.detections = tracking::detections_with_tracks(detections_of(fused, sources, stream_of_source, out_frame), reports, out_frame);
    return out;
  }

  size_t alive() const { return tracker_.alive(); }

 private:
  // Each fused detection as its strongest member, moved to the fused position (output frame),
  // with its members as sources where the run fuses several.
  std::vector<Detection> detections_of(const std::vector<tracking::FusedDetection>& fused,
                                       const std::vector<tracking::FusionSource>& sources,
                                       const std::vector<int>& stream_of_source,
                                       const tracking::TrackFrame& out_frame) const {
    const Pose to_out = out_frame.camera_to_track.inverse();
    std::vector<Detection> out;
    for (const auto& f : fused) {
      const auto& best = f.members.front();
      Detection d = (*sources[best.source].detections)[best.detection];
      const Eigen::Vector2d& p = f.measurement.position;
      d.center = to_out.apply(Eigen::Vector3d(p.x(), p.y(), f.center_height));
      d.score = f.measurement.score;
      if (sources.size() > 1)
        for (const auto& m : f.members) {
          const Detection& s = (*sources[m.source].detections)[m.detection];
          d.sources.push_back({stream_of_source[m.source], s.method, s.center, s.score});
        }
      out.push_back(std::move(d));
    }
    return out;
  }

  const SchedulerOptions& options_;
  bool world_;
  tracking::PeopleTracker tracker_;
};

DetectionsFile file_header(const std::vector<std::unique_ptr<StreamRun>>& runs) {
  DetectionsFile f;
  f.backend = runs.front()->backend_description();
  if (runs.size() > 1) f.ground_plane = FloorPlane{{0, 0, 1, 0}};
  return f;
}

// The frames of the next time step: the earliest held frame, and each other stream's earliest
// if it is within same_step_s of it. Empty when every stream has ended.
std::vector<DetectedFrame> next_step(std::vector<TimeOrder>& order, double same_step_s) {
  std::optional<double> t;
  std::vector<std::optional<double>> heads;
  for (TimeOrder& o : order) {
    heads.push_back(o.head());
    if (heads.back() && (!t || *heads.back() < *t)) t = heads.back();
  }
  std::vector<DetectedFrame> step;
  for (size_t s = 0; s < order.size(); ++s)
    if (heads[s] && *heads[s] - *t <= same_step_s) step.push_back(order[s].take());
  return step;
}

// Frames older than the last tracked step cannot be tracked any more (another stream's later
// frame was tracked first): counted late, with a warning naming their stream.
size_t drop_late(std::vector<DetectedFrame>& step, const std::optional<double>& last_t,
                 const std::vector<StreamSpec>& streams) {
  const size_t before = step.size();
  std::erase_if(step, [&](const DetectedFrame& f) {
    if (!last_t || f.time_s >= *last_t) return false;
    log_message(LogLevel::Warning, streams[f.stream].input + ": " + f.name + " at " + std::to_string(f.time_s) +
                                       " s came after a step at " + std::to_string(*last_t) + " s; not tracked");
    return true;
  });
  return before - step.size();
}

// One sample of what the process and the streams' backends hold.
nlohmann::json resource_sample(size_t steps, size_t frames, const std::vector<std::unique_ptr<StreamRun>>& runs) {
  const ProcessUsage p = process_usage();
  BackendUsage b;
  for (const auto& r : runs) b += r->usage();
  return {{"steps", steps},           {"frames", frames},
          {"resident_kib", p.resident_kib}, {"open_files", p.open_files},
          {"buffers", b.buffers},       {"buffer_bytes", b.buffer_bytes},
          {"device_objects", b.device_objects}, {"pipeline_cache_bytes", b.pipeline_cache_bytes}};
}

double earliest(const std::vector<DetectedFrame>& step) {
  double t = step.front().time_s;
  for (const DetectedFrame& f : step) t = std::min(t, f.time_s);
  return t;
}

}  // namespace

RunResult run_streams(const std::vector<StreamSpec>& streams, const SchedulerOptions& options) {
  require(!streams.empty(), "run_streams: no input stream");
  StageTelemetry telemetry;
  std::vector<std::unique_ptr<StreamRun>> runs;
  size_t total = 0;
  for (size_t s = 0; s < streams.size(); ++s) {
    runs.push_back(std::make_unique<StreamRun>(static_cast<int>(s), streams[s], options, telemetry));
    total += runs.back()->size();
  }
  const Clock::time_point started = Clock::now();
  for (auto& r : runs) r->start();
  std::vector<TimeOrder> order;
  for (size_t s = 0; s < runs.size(); ++s) order.emplace_back(*runs[s], streams[s].input, options.reorder_window_s);
  const bool world = runs.size() > 1;
  SchedulerOptions tracked = options;
  if (options.weak_fraction > 0) {
    tracked.tracking.kalman.high_score = runs.front()->detection_threshold();
    tracked.tracking.kalman.low_score = options.weak_fraction * tracked.tracking.kalman.high_score;
  }
  StepTracker tracker(tracked, world);
  RunResult result{file_header(runs), {}};
  Progress progress{0, 0, total, 0, 0};
  std::optional<double> last_t;
  size_t late = 0;
  nlohmann::json resources = nlohmann::json::array();
  for (std::vector<DetectedFrame> step = next_step(order, options.same_step_s); !step.empty();
       step = next_step(order, options.same_step_s)) {
    late += drop_late(step, last_t, streams);
    if (step.empty()) continue;
    for (const DetectedFrame& f : step)
      require(!world || f.camera_to_world, streams[f.stream].input + ": frame " + std::to_string(f.number) +
                                               " has no camera_to_world; several streams are fused in the world "
                                               "frame, so each camera needs its pose");
    const Clock::time_point t0 = Clock::now();
    last_t = earliest(step);
    FrameDetections tracked_frame = tracker.step(*last_t, static_cast<int>(progress.steps), step);
    telemetry.record("track", ms_since(t0));
    if (options.on_step) options.on_step(tracked_frame, step.front().depth.get());
    if (options.keep_frames) result.tracks.frames.push_back(std::move(tracked_frame));
    for (const DetectedFrame& f : step) {
      telemetry.record("latency", ms_since(f.loaded_at));
      if (!result.tracks.camera && f.depth && f.depth->camera && !world) result.tracks.camera = *f.depth->camera;
      for (const Detections& d : f.by_method)
        if (!world && !result.tracks.ground_plane && d.floor_origin != FloorOrigin::Missing) result.tracks.ground_plane = d.floor;
    }
    progress.steps += 1;
    progress.frames += step.size();
    const double wall = ms_since(started) / 1000;
    progress.fps = wall > 0 ? static_cast<double>(progress.steps) / wall : 0;
    progress.tracks_alive = tracker.alive();
    if (options.on_progress) options.on_progress(progress);
    if (options.resources_every > 0 && progress.steps % options.resources_every == 0)
      resources.push_back(resource_sample(progress.steps, progress.frames, runs));
  }
  if (options.resources_every > 0 && progress.steps % options.resources_every != 0)
    resources.push_back(resource_sample(progress.steps, progress.frames, runs));
  const double wall_s = ms_since(started) / 1000;
  result.telemetry = telemetry.to_json(progress.frames, wall_s);
  size_t dropped = 0, resets = 0, lost = 0;
  for (size_t s = 0; s < runs.size(); ++s) {
    late += order[s].late();
    dropped += runs[s]->dropped();
    resets += runs[s]->device_resets();
    lost += runs[s]->frames_lost();
  }
  result.telemetry["steps"] = progress.steps;
  result.telemetry["late_frames"] = late;
  result.telemetry["dropped_frames"] = dropped;
  result.telemetry["device_resets"] = resets;
  result.telemetry["frames_lost_to_devices"] = lost;
  result.telemetry["in_flight"] = options.in_flight;
  result.telemetry["streams"] = runs.size();
  if (options.resources_every > 0) result.telemetry["resources"] = std::move(resources);
  return result;
}

}  // namespace vkp::scheduler
