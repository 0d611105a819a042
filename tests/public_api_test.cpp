// The public API (include/vkpeople/) against the engine underneath: it must give the same
// answers, name the field at fault, carry an ErrorCode, and speak only through the log callback.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <vkpeople/vkpeople.hpp>

#include <vkpeople/io.hpp>
#include "engine/rdsf/rdsf_detector.h"
#include "engine/stereo/block_matcher.h"
#include "engine/stereo/sgm_matcher.h"
#include "host/model_paths.h"
#include "kernels_cpu/cpu_backend.h"
#include "test_support.h"

namespace vkp {
namespace {

std::shared_ptr<Backend> cpu() { return create_backend(BackendKind::Cpu).backend; }

template <class F>
Error error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no Error thrown";
  return Error("none");
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(PublicApi, CpuBackendIsWhatItSays) {
  const CreatedBackend b = create_backend(BackendKind::Cpu);
  ASSERT_NE(b.backend, nullptr);
  EXPECT_EQ(b.info.kind, BackendKind::Cpu);
  EXPECT_EQ(b.info.name, "cpu");
  EXPECT_TRUE(b.info.fallback_reason.empty());
  EXPECT_EQ(describe(*b.backend).description, b.info.description);
}

TEST(PublicApi, VulkanBackendWithAMissingDeviceIsAnErrorNotAFallback) {
  VulkanOptions o;
  o.device_index = 99;
  const Error e = error_of([&] { create_backend(BackendKind::Vulkan, o); });
  EXPECT_TRUE(contains(e.what(), "VulkanOptions::device_index")) << e.what();
}

TEST(PublicApi, AutoReportsWhatItChose) {
  const CreatedBackend b = create_backend(BackendKind::Auto);
  ASSERT_NE(b.backend, nullptr);
  EXPECT_NE(b.info.kind, BackendKind::Auto);
  EXPECT_EQ(b.info.kind == BackendKind::Cpu, !b.info.fallback_reason.empty() || b.info.name == "cpu");
}

TEST(PublicApi, DetectorsAreFoundByName) {
  const auto names = PeopleDetector::registered();
  EXPECT_NE(std::find(names.begin(), names.end(), "rdsf"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "planview"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "slices"), names.end());
  const Error e = error_of([] { PeopleDetector::create("no-such-method", {.backend = cpu()}); });
  EXPECT_TRUE(contains(e.what(), "no-such-method") && contains(e.what(), "rdsf")) << e.what();
}

TEST(PublicApi, MissingModelNamesTheField) {
  DetectorParams p{.backend = cpu()};
  p.model_path = "/nonexistent/rdsf.json";
  const Error e = error_of([&] { PeopleDetector::create("rdsf", p); });
  EXPECT_TRUE(contains(e.what(), "DetectorParams::model_path")) << e.what();
  EXPECT_EQ(e.code(), ErrorCode::Io) << e.what();
}

TEST(PublicApi, RegisteredDetectorsCanBeAddedButNotReplaced) {
  struct Fixed final : PeopleDetector {
    std::string name() const override { return "fixed"; }
    std::vector<Sensor> required_sensors() const override { return {Sensor::Thermal}; }
    BackendInfo backend() const override { return {}; }
    void reset() override {}
    Detections run_detect(const SensorFrame&) override { return Detections{{Detection{}}}; }
  };
  register_detector("test-fixed", [](const DetectorParams&) { return std::make_unique<Fixed>(); });
  auto d = PeopleDetector::create("test-fixed");
  SensorFrame f;
  f.source = "frame 3";
  const Error missing = error_of([&] { d->detect(f); });
  EXPECT_TRUE(contains(missing.what(), "frame 3") && contains(missing.what(), "needs thermal")) << missing.what();
  f.thermal = ThermalImage{};
  EXPECT_EQ(d->detect(f).people.size(), 1u);
  EXPECT_THROW(register_detector("test-fixed", [](const DetectorParams&) { return std::make_unique<Fixed>(); }), Error);
  EXPECT_THROW(register_detector("rdsf", [](const DetectorParams&) { return std::make_unique<Fixed>(); }), Error);
}

TEST(PublicApi, RdsfThroughTheApiEqualsTheEngine) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const DepthFrame depth = load_depth_frame(pcd.string(), std::nullopt);
  DetectorParams p{.backend = cpu()};
  p.model_path = default_model_path("rdsf.json");
  p.keep_windows = true;
  auto api = PeopleDetector::create("rdsf", p);
  const Detections d = api->detect(SensorFrame::from_depth(depth));

  CpuBackend engine_backend;
  rdsf::Detector engine(engine_backend, rdsf::read_model(p.model_path.string()));
  const rdsf::FrameResult r = engine.detect(depth, PinholeCamera(*depth.camera), d.floor);
  ASSERT_EQ(d.people.size(), r.detections.size());
  for (size_t i = 0; i < r.detections.size(); ++i) {
    EXPECT_EQ(d.people[i].center, r.detections[i].center);
    EXPECT_EQ(d.people[i].score, r.detections[i].score);
  }
  EXPECT_EQ(d.windows.size(), r.windows.size());
  EXPECT_EQ(d.windows_scanned, r.windows.size());
  EXPECT_EQ(d.people.size(), 5u);
  EXPECT_EQ(d.floor_origin, FloorOrigin::Estimated);
  EXPECT_EQ(api->detect(SensorFrame::from_depth(depth)).floor_origin, FloorOrigin::Reused)
      << "the second frame keeps the floor";
}

namespace {

// A frame of the same camera in which the sensor read nothing (a lens covered, a dark floor).
DepthFrame blank_like(const DepthFrame& f) {
  DepthFrame b = f;
  std::fill(b.depth_m.begin(), b.depth_m.end(), 0.0f);
  b.rgb.clear();
  b.source = "blank";
  return b;
}

struct Warnings {
  std::vector<std::string> lines;
  Warnings() {
    set_log_callback([this](LogLevel level, std::string_view m) {
      if (level == LogLevel::Warning) lines.emplace_back(m);
    });
  }
  ~Warnings() { set_log_callback({}); }
};

}  // namespace

// The depth detectors track the floor the same way (FrameFloor).
TEST(PublicApi, AFrameWithoutFloorGivesNoDetectionsAndTheStreamGoesOn) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const DepthFrame depth = load_depth_frame(pcd.string(), std::nullopt);
  for (const std::string method : {"rdsf", "planview", "slices"}) {
    SCOPED_TRACE(method);
    auto api = PeopleDetector::create(method, {.backend = cpu(), .model_path = default_model_path(method + ".json")});
    Warnings w;
    const Detections none = api->detect(SensorFrame::from_depth(blank_like(depth)));
    EXPECT_EQ(none.floor_origin, FloorOrigin::Missing);
    EXPECT_TRUE(none.people.empty());
    ASSERT_EQ(w.lines.size(), 1u);
    EXPECT_TRUE(contains(w.lines[0], "blank: no floor found")) << w.lines[0];

    const Detections seen = api->detect(SensorFrame::from_depth(depth));
    EXPECT_EQ(seen.floor_origin, FloorOrigin::Estimated);
    EXPECT_EQ(seen.people.size(), method == "slices" ? 6u : 5u);  // slices: 4 people, 2 false (detect_cli_test)
    const Detections kept = api->detect(SensorFrame::from_depth(blank_like(depth)));
    EXPECT_EQ(kept.floor_origin, FloorOrigin::Kept);
    EXPECT_EQ(kept.floor.coeffs, seen.floor.coeffs);
    EXPECT_EQ(w.lines.size(), 2u) << "one warning per floorless frame";
  }
}

TEST(PublicApi, TheCameraMountSeedsTheFloor) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const DepthFrame depth = load_depth_frame(pcd.string(), std::nullopt);
  auto api = PeopleDetector::create("rdsf", {.backend = cpu(), .model_path = default_model_path("rdsf.json")});
  // five_people's camera: 1.27 m up, looking down 4.4 deg (PCL's plane); world z up.
  const FloorPlane pcl{{0.0103586, -0.997011, -0.0765573, 1.26614}};
  Pose mount;
  const Eigen::Vector3d up = pcl.normal().normalized();
  const Eigen::Vector3d right = Eigen::Vector3d::UnitX() - up.x() * up;
  const Eigen::Vector3d forward = up.cross(right.normalized());
  mount.rotation.row(0) = right.normalized().transpose();
  mount.rotation.row(1) = forward.transpose();
  mount.rotation.row(2) = up.transpose();
  mount.translation = {0, 0, pcl.camera_height()};
  ASSERT_NEAR((floor_from_camera_to_world(mount).coeffs - Eigen::Vector4d(up.x(), up.y(), up.z(), 1.26614)).norm(), 0,
              1e-9);

  Warnings w;
  SensorFrame blank = SensorFrame::from_depth(blank_like(depth));
  blank.camera.camera_to_world = mount;
  const Detections first = api->detect(blank);
  EXPECT_EQ(first.floor_origin, FloorOrigin::Mount);
  EXPECT_NEAR((first.floor.coeffs - floor_from_camera_to_world(mount).coeffs).norm(), 0, 1e-12);
  EXPECT_EQ(w.lines.size(), 1u);

  SensorFrame real = SensorFrame::from_depth(depth);
  real.camera.camera_to_world = mount;
  const Detections found = api->detect(real);
  EXPECT_EQ(found.floor_origin, FloorOrigin::Estimated) << "the frame's own floor agrees with the mount";
  EXPECT_EQ(found.people.size(), 5u);

  // A mount 0.6 m off: the plane the frame shows is not the floor it describes, so the mount wins.
  api->reset();
  Pose wrong = mount;
  wrong.translation.z() += 0.6;
  real.camera.camera_to_world = wrong;
  EXPECT_EQ(api->detect(real).floor_origin, FloorOrigin::Mount);
}

// submit(i) before wait(i-1): the same people, floors and window counts as detect(), frame by
// frame, through a floorless frame and back; a handle waits once.
TEST(PublicApi, SubmittedFramesGiveWhatDetectGives) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const DepthFrame depth = load_depth_frame(pcd.string(), std::nullopt);
  const std::vector<SensorFrame> frames = {SensorFrame::from_depth(depth), SensorFrame::from_depth(blank_like(depth)),
                                           SensorFrame::from_depth(depth)};
  const DetectorParams p{.backend = cpu(), .model_path = default_model_path("rdsf.json")};
  auto sync = PeopleDetector::create("rdsf", p);
  auto piped = PeopleDetector::create("rdsf", p);
  std::vector<Detections> expected, got;
  for (const auto& f : frames) expected.push_back(sync->detect(f));
  std::optional<PendingDetections> previous;
  for (const auto& f : frames) {
    PendingDetections next = piped->submit(f);
    if (previous) got.push_back(previous->wait());
    previous.emplace(std::move(next));
  }
  got.push_back(previous->wait());
  EXPECT_THROW(previous->wait(), Error);
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].floor_origin, expected[i].floor_origin) << "frame " << i;
    EXPECT_EQ(got[i].windows_scanned, expected[i].windows_scanned) << "frame " << i;
    ASSERT_EQ(got[i].people.size(), expected[i].people.size()) << "frame " << i;
    for (size_t k = 0; k < got[i].people.size(); ++k) {
      EXPECT_EQ(got[i].people[k].center, expected[i].people[k].center);
      EXPECT_EQ(got[i].people[k].score, expected[i].people[k].score);
    }
  }
  EXPECT_EQ(got[0].people.size(), 5u);
  // A detector destroyed with a frame on the device, its handle never waited on: no crash.
  auto dropped = PeopleDetector::create("rdsf", p);
  { PendingDetections never = dropped->submit(frames[0]); }
  dropped.reset();
}

// DetectorParams::min_score: below the model's threshold the detector reports weaker people too,
// and every one it reports at its own threshold is among them.
TEST(PublicApi, AMinScoreBelowTheThresholdReportsWeakerPeopleToo) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const SensorFrame frame = SensorFrame::from_depth(load_depth_frame(pcd.string(), std::nullopt));
  DetectorParams p{.backend = cpu(), .model_path = default_model_path("rdsf.json")};
  auto own = PeopleDetector::create("rdsf", p);
  ASSERT_GT(own->detection_threshold(), 0);
  const Detections strong = own->detect(frame);
  p.min_score = 0.0;
  const Detections all = PeopleDetector::create("rdsf", p)->detect(frame);
  EXPECT_GE(all.people.size(), strong.people.size());
  for (const Detection& s : strong.people)
    EXPECT_TRUE(std::any_of(all.people.begin(), all.people.end(), [&](const Detection& a) { return a.center == s.center; }));
  p.min_score = -1.0;
  EXPECT_TRUE(contains(error_of([&] { PeopleDetector::create("rdsf", p); }).what(), "DetectorParams::min_score"));
}

TEST(PublicApi, DecimationDetectsAtLowerResolutionAndReportsFramePixels) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  const SensorFrame frame = SensorFrame::from_depth(load_depth_frame(pcd.string(), std::nullopt));
  DetectorParams p{.backend = cpu(), .model_path = default_model_path("rdsf.json")};
  const Detections full = PeopleDetector::create("rdsf", p)->detect(frame);
  p.rdsf.decimation = 2;
  const Detections half = PeopleDetector::create("rdsf", p)->detect(frame);
  ASSERT_EQ(full.people.size(), 5u);
  ASSERT_EQ(half.people.size(), 5u);
  for (const Detection& h : half.people) {
    const auto same = std::min_element(full.people.begin(), full.people.end(), [&](const Detection& a, const Detection& b) {
      return (a.center - h.center).norm() < (b.center - h.center).norm();
    });
    EXPECT_LT((same->center - h.center).norm(), 0.1) << "the same person in 3D";
    // Boxes in the frame's pixels: placed against the projection of the person's centre in the
    // frame as the full-resolution box is (to a few pixels), and as tall at that depth.
    const Intrinsics& k = *frame.depth->camera;
    const auto offset = [&](const Detection& d) { return d.box.u + d.box.w / 2 - (k.cx + k.fx * d.center.x() / d.center.z()); };
    EXPECT_NEAR(offset(h), offset(*same), 4.0);
    EXPECT_NEAR(h.box.h, same->box.h * same->center.z() / h.center.z(), 0.1 * same->box.h);
  }
  p.rdsf.decimation = 5;
  EXPECT_TRUE(contains(error_of([&] { PeopleDetector::create("rdsf", p); }).what(), "RdsfParams::decimation"));
}

TEST(PublicApi, DepthFrameWithoutCameraIsNamed) {
  auto d = PeopleDetector::create("rdsf", {.backend = cpu(), .model_path = default_model_path("rdsf.json")});
  DepthFrame f;
  f.width = f.height = 4;
  f.depth_m.assign(16, 1.0f);
  f.source = "x.png";
  const Error e = error_of([&] { d->detect(SensorFrame::from_depth(f)); });
  EXPECT_TRUE(contains(e.what(), "x.png") && contains(e.what(), "DepthFrame::camera")) << e.what();
}

TEST(PublicApi, StereoMatchersEqualTheEngine) {
  VKP_REQUIRE_DATA(left_path, "middlebury/teddy/im2.png");
  const StereoPair pair = read_stereo_pair(left_path.string(), test::shared_data_file("middlebury/teddy/im6.png").string());
  auto bm = StereoMatcher::create(StereoMethod::BlockMatching, {.backend = cpu(), .max_disparity = 64});
  CpuBackend engine_backend;
  BlockMatcher engine_bm(engine_backend, default_block_match_params(pair.left.shape, 64), false);
  EXPECT_EQ(bm->compute(pair.left, pair.right).values, engine_bm.compute(pair.left, pair.right).values);
  EXPECT_EQ(bm->method(), StereoMethod::BlockMatching);
  EXPECT_FALSE(bm->last_times().empty());

  auto sgm = StereoMatcher::create(StereoMethod::Sgm, {.backend = cpu(), .max_disparity = 64});
  SgmParams sp;
  sp.disparities = 64;
  EXPECT_EQ(sgm->compute(pair.left, pair.right).values, compute_sgm(engine_backend, pair.left, pair.right, sp).values);
}

TEST(PublicApi, StereoParamsErrorsNameTheField) {
  EXPECT_TRUE(contains(error_of([] { StereoMatcher::create(StereoMethod::Subtraction, {.backend = cpu()}); }).what(),
                       "StereoParams::background"));
  EXPECT_TRUE(contains(error_of([] { StereoMatcher::create(StereoMethod::Sgm, {.backend = cpu(), .max_disparity = 30}); }).what(),
                       "StereoParams::max_disparity"));
  EXPECT_TRUE(contains(error_of([] { StereoMatcher::create(StereoMethod::BlockMatching, {.backend = cpu(), .block = 4}); }).what(),
                       "StereoParams::block"));
  // SGM searches beyond block matching's 256 disparities.
  EXPECT_NO_THROW(StereoMatcher::create(StereoMethod::Sgm, {.backend = cpu(), .max_disparity = 512}));
}

TEST(PublicApi, ReadersReportIoErrors) {
  const Error e = error_of([] { read_pcd("/nonexistent/cloud.pcd"); });
  EXPECT_EQ(e.code(), ErrorCode::Io);
  EXPECT_TRUE(contains(e.what(), "/nonexistent/cloud.pcd")) << e.what();
  EXPECT_EQ(error_of([] { read_camera_file("/nonexistent/cam.yml"); }).code(), ErrorCode::Io);
}

TEST(PublicApi, ThermalAndColourImagesAreRead) {
  VKP_REQUIRE_DATA(view, "middlebury/teddy/im2.png");
  const ColorImage c = read_color_image(view.string());
  const GrayImage g = read_gray_image(view.string());
  ASSERT_EQ(c.shape, g.shape);
  EXPECT_EQ(c.rgb.size(), 3 * c.shape.pixels());
  EXPECT_EQ(error_of([&] { read_thermal_image(view.string()); }).code(), ErrorCode::Io) << "three channels";
  // Any single-channel 16-bit PNG reads as raw values: a real depth frame stands in for one here.
  VKP_REQUIRE_DATA(png16, "real_depth_dev/uc3m_height01/depth.png");
  const ThermalImage t = read_thermal_image(png16.string(), 0.01);
  EXPECT_EQ(t.shape, (ImageShape{640, 480}));
  EXPECT_TRUE(t.radiometric());
  EXPECT_EQ(error_of([&] { read_thermal_image(png16.string(), -1.0); }).code(), ErrorCode::InvalidArgument);
}

TEST(PublicApi, TheLibrarySpeaksThroughTheLogCallback) {
  VKP_REQUIRE_DATA(pcd, "five_people/five_people.pcd");
  std::vector<std::string> messages;
  set_log_callback([&](LogLevel level, std::string_view m) {
    if (level == LogLevel::Info) messages.emplace_back(m);
  });
  testing::internal::CaptureStderr();
  load_depth_frame(pcd.string(), std::nullopt);
  const std::string printed = testing::internal::GetCapturedStderr();
  set_log_callback({});
  EXPECT_TRUE(printed.empty()) << "the library printed: " << printed;
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_TRUE(contains(messages[0], "recovered fx=")) << messages[0];
}

TEST(PublicApi, EnvironmentOptionsAreParsed) {
  setenv("VKPEOPLE_LOCAL_SIZE", "128", 1);
  setenv("VKPEOPLE_PIPELINE_CACHE", "off", 1);
  const VulkanOptions o = vulkan_options_from_environment();
  EXPECT_EQ(o.local_size, 128u);
  EXPECT_FALSE(o.use_pipeline_cache);
  setenv("VKPEOPLE_LOCAL_SIZE", "many", 1);
  const Error e = error_of([] { vulkan_options_from_environment(); });
  EXPECT_TRUE(contains(e.what(), "VKPEOPLE_LOCAL_SIZE")) << e.what();
  unsetenv("VKPEOPLE_LOCAL_SIZE");
  unsetenv("VKPEOPLE_PIPELINE_CACHE");
}

}  // namespace
}  // namespace vkp
