// The scheduler: the same tracks whatever the frames in flight and the backend, two streams of
// one scene fused into one set of people, queues that push back or drop the oldest, and errors
// that name the stream.
#include <gtest/gtest.h>

#include <sstream>
#include <thread>

#include <vkpeople/io.hpp>

#include "engine/core/error.h"
#include "host/scheduler/bounded_queue.h"
#include "host/scheduler/scheduler.h"
#include "test_support.h"

namespace vkp::scheduler {
namespace {

// A short simulated office sequence, written once per process.
const std::string& office() { return test::small_office_dataset(); }

SchedulerOptions options(int in_flight, BackendKind kind) {
  SchedulerOptions o;
  o.in_flight = in_flight;
  o.make_backend = [kind] { return create_backend(kind).backend; };
  o.detector.model_path = std::string(VKP_SOURCE_DIR) + "/models/rdsf.json";
  return o;
}

std::string tracks_json(const RunResult& r) {
  DetectionsFile f = r.tracks;
  f.backend.clear();
  return detections_to_json(f, 1);
}

// One line per detection: method, track, floor position, score.
std::string describe(const std::vector<Detection>& ds) {
  std::ostringstream out;
  for (const Detection& d : ds)
    out << "  " << d.method << " track " << (d.track_id ? std::to_string(*d.track_id) : "-") << " at ("
        << d.center.x() << ", " << d.center.y() << ", " << d.center.z() << ") score " << d.score << "\n";
  return out.str();
}

size_t tracked(const DetectionsFile& f) {
  size_t n = 0;
  for (const auto& fr : f.frames)
    for (const auto& d : fr.detections) n += d.track_id.has_value();
  return n;
}

TEST(Scheduler, TheTracksDoNotDependOnTheFramesInFlight) {
  const RunResult one = run_streams({{office()}}, options(1, BackendKind::Cpu));
  ASSERT_EQ(one.tracks.frames.size(), 12u);
  EXPECT_GT(tracked(one.tracks), 0u) << "the office sequence has people to track";
  for (int n : {2, 4}) {
    const RunResult r = run_streams({{office()}}, options(n, BackendKind::Cpu));
    EXPECT_EQ(tracks_json(r), tracks_json(one)) << "in_flight " << n;
    EXPECT_EQ(r.telemetry["in_flight"], n);
  }
  EXPECT_TRUE(one.telemetry["stages"].contains("detect_submit"));
  EXPECT_TRUE(one.telemetry["stages"].contains("track"));
  EXPECT_GT(one.telemetry["fps"].get<double>(), 0);
}

TEST(Scheduler, TheTracksDoNotDependOnTheBackend) {
  if (!test::vulkan_backend()) GTEST_SKIP() << "no Vulkan device: " << test::vulkan_unavailable_reason();
  const RunResult cpu = run_streams({{office()}}, options(2, BackendKind::Cpu));
  const RunResult vk = run_streams({{office()}}, options(2, BackendKind::Vulkan));
  ASSERT_EQ(cpu.tracks.frames.size(), vk.tracks.frames.size());
  for (size_t i = 0; i < cpu.tracks.frames.size(); ++i) {
    const auto& a = cpu.tracks.frames[i].detections;
    const auto& b = vk.tracks.frames[i].detections;
    ASSERT_EQ(a.size(), b.size()) << "frame " << i;
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].track_id, b[k].track_id) << "frame " << i;
      EXPECT_LT((a[k].center - b[k].center).norm(), 1e-3) << "frame " << i;
    }
  }
}

TEST(Scheduler, TwoStreamsOfOneSceneAreFusedInTheWorldFrame) {
  const RunResult one = run_streams({{office()}}, options(2, BackendKind::Cpu));
  const RunResult two = run_streams({{office()}, {office()}}, options(2, BackendKind::Cpu));
  ASSERT_EQ(two.tracks.frames.size(), one.tracks.frames.size()) << "frames at one time are one step";
  EXPECT_EQ(two.telemetry["streams"], 2);
  ASSERT_TRUE(two.tracks.ground_plane.has_value());
  EXPECT_EQ(two.tracks.ground_plane->coeffs, Eigen::Vector4d(0, 0, 1, 0));
  // The detections of each step, not the tracks coasting without one: a fused detection's
  // covariance is tighter than one stream's, so the tracker may keep or drop an unconfirmed
  // track differently.
  const auto measured = [](const std::vector<Detection>& ds) {
    std::vector<Detection> out;
    for (const Detection& d : ds)
      if (d.method != "track") out.push_back(d);
    return out;
  };
  for (size_t i = 0; i < one.tracks.frames.size(); ++i) {
    const auto a = measured(one.tracks.frames[i].detections);
    const auto b = measured(two.tracks.frames[i].detections);
    ASSERT_EQ(a.size(), b.size()) << "the same people, each seen twice, fused: frame " << i << "\none stream:\n"
                                  << describe(a) << "two streams:\n" << describe(b);
    for (const Detection& d : b) {
      ASSERT_EQ(d.sources.size(), 2u);
      EXPECT_NE(d.sources[0].stream, d.sources[1].stream);
    }
  }
}

TEST(Scheduler, ALiveStreamDropsFramesItCannotKeepUpWithAndSaysHowMany) {
  SchedulerOptions o = options(1, BackendKind::Cpu);
  const RunResult r = run_streams({{office(), std::nullopt, true}}, o);
  const size_t dropped = r.telemetry["dropped_frames"].get<size_t>();
  EXPECT_EQ(r.tracks.frames.size() + dropped, 12u) << "every frame is tracked or counted as dropped";
  const RunResult file = run_streams({{office()}}, o);
  EXPECT_EQ(file.telemetry["dropped_frames"], 0) << "a file stream never drops";
}

// A run that keeps no frames still tracks every step (on_step sees them), and samples what the
// process and its backends hold every few steps and after the last.
TEST(Scheduler, ARunWithoutFramesSamplesItsResources) {
  SchedulerOptions o = options(2, BackendKind::Cpu);
  o.keep_frames = false;
  o.resources_every = 5;
  size_t seen = 0;
  o.on_step = [&](const FrameDetections&, const DepthFrame*) { ++seen; };
  const RunResult r = run_streams({{office()}}, o);
  EXPECT_TRUE(r.tracks.frames.empty());
  EXPECT_EQ(seen, 12u);
  const auto& samples = r.telemetry.at("resources");
  ASSERT_EQ(samples.size(), 3u) << samples.dump();  // after steps 5, 10 and 12
  EXPECT_EQ(samples[2].at("steps"), 12);
  for (const auto& s : samples) {
    EXPECT_GT(s.at("resident_kib").get<int64_t>(), 0);
    EXPECT_GT(s.at("open_files").get<int64_t>(), 0);
    EXPECT_GT(s.at("buffers").get<int64_t>(), 0) << "the detector's histograms and windows";
  }
}

TEST(Scheduler, ABadStreamIsAnErrorNamingIt) {
  try {
    run_streams({{office()}, {"/nonexistent/stream.pcd"}}, options(2, BackendKind::Cpu));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/stream.pcd"), std::string::npos) << e.what();
  }
}

TEST(BoundedQueue, APushWaitsWhileTheQueueIsFull) {
  BoundedQueue<int> q(2);
  ASSERT_TRUE(q.push(1));
  ASSERT_TRUE(q.push(2));
  std::atomic<bool> pushed = false;
  std::thread producer([&] {
    q.push(3);
    pushed = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(pushed) << "back-pressure: the third push waits";
  EXPECT_EQ(q.pop(), 1);
  producer.join();
  EXPECT_TRUE(pushed);
  EXPECT_EQ(q.pop(), 2);
  EXPECT_EQ(q.pop(), 3);
  q.close();
  EXPECT_EQ(q.pop(), std::nullopt);
  EXPECT_FALSE(q.push(4)) << "a closed queue takes nothing";
}

TEST(BoundedQueue, ALiveSourceDropsTheOldestFrame) {
  BoundedQueue<int> q(2);
  EXPECT_EQ(q.push_dropping_oldest(1), 0u);
  EXPECT_EQ(q.push_dropping_oldest(2), 0u);
  EXPECT_EQ(q.push_dropping_oldest(3), 1u);
  EXPECT_EQ(q.pop(), 2);
  EXPECT_EQ(q.pop(), 3);
}

}  // namespace
}  // namespace vkp::scheduler
