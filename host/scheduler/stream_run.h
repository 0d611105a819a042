// One stream of the scheduler: its loader thread (reads and decodes frames) and its lane thread
// (its detectors, each on its own backend), joined by bounded queues; the detected frames come
// out of next() in the stream's own order.
#pragma once
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <vkpeople/detector.hpp>
#include <vkpeople/error.hpp>
#include <vkpeople/io.hpp>

#include "engine/kernels/backend.h"
#include "host/scheduler/bounded_queue.h"
#include "host/scheduler/scheduler.h"
#include "host/scheduler/stage_telemetry.h"

namespace vkp::scheduler {

// A frame after its detectors.
struct DetectedFrame {
  int stream = 0;
  int number = 0;
  std::string name;
  double time_s = 0;
  std::optional<Pose> camera_to_world;
  std::shared_ptr<const DepthFrame> depth;  // for the occlusion test; null without depth
  std::vector<Detections> by_method;        // SchedulerOptions::methods' order
  Clock::time_point loaded_at;
};

class StreamRun {
 public:
  StreamRun(int id, const StreamSpec& spec, const SchedulerOptions& options, StageTelemetry& telemetry);
  ~StreamRun();
  StreamRun(const StreamRun&) = delete;
  StreamRun& operator=(const StreamRun&) = delete;

  void start();
  // The next detected frame; nullopt at the end. Rethrows a loader's or lane's error.
  std::optional<DetectedFrame> next();
  size_t size() const { return source_.size(); }
  size_t dropped() const { return dropped_; }
  std::string backend_description() const;
  BackendUsage usage() const;  // its detectors' backends together
  size_t device_resets() const { return device_resets_; }
  size_t frames_lost() const { return frames_lost_; }  // to lost devices
  double detection_threshold() const;  // the first detector's own

 private:
  struct Loaded {
    DetectedFrame meta;
    SensorFrame frame;
  };
  struct InFlight {
    DetectedFrame meta;
    std::vector<PendingDetections> pending;
  };

  void load_all();
  void detect_all();
  InFlight submit(Loaded loaded);
  bool finish(InFlight in_flight);  // false: the stream was stopped
  void fail(std::exception_ptr e);
  void recreate_detectors(const Error& e, int frame, size_t lost);
  // A device lost again before a frame gets through is not a fault to recover from.
  static constexpr int kMaxResetsInARow = 3;
  void stop();

  int id_;
  StreamSpec spec_;
  const SchedulerOptions& options_;
  StageTelemetry& telemetry_;
  FrameSource source_;
  std::vector<std::shared_ptr<Backend>> backends_;  // before detectors_: made first, outlive them
  std::vector<std::unique_ptr<PeopleDetector>> detectors_;
  BoundedQueue<Loaded> loaded_;
  BoundedQueue<DetectedFrame> detected_;
  std::thread loader_, lane_;
  std::exception_ptr error_;
  std::mutex error_mutex_;
  std::atomic<size_t> dropped_{0};
  std::atomic<size_t> device_resets_{0}, frames_lost_{0};
  mutable std::mutex backends_mutex_;  // backends_ and detectors_ change when a device is lost
};

}  // namespace vkp::scheduler
