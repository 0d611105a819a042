// Device faults, injected through the Vulkan runtime's own seam (host/vulkan/fault_injection.h):
// out of device memory, a lost device, a driver without a needed feature, and pipeline cache
// files that are corrupt or shared by two users. Each is one clear error or a recovery, and the
// backend or the stream goes on afterwards.
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include <vkpeople/backend.hpp>

#include "engine/core/error.h"
#include "host/vulkan/fault_injection.h"
#include "host/vulkan/pipeline_cache.h"
#include "host/vulkan_backend.h"
#include "host/scheduler/scheduler.h"
#include "test_support.h"

namespace vkp {
namespace {

// A copy through the device, checked: the backend still works.
void expect_usable(Backend& b) {
  auto src = b.create_buffer(256), dst = b.create_buffer(256);
  std::vector<uint32_t> data(64), got(64);
  for (uint32_t i = 0; i < 64; ++i) data[i] = i * 2654435761u;
  b.upload(*src, data.data(), 256);
  Frame recording = b.begin_frame();
  b.copy_buffer(*src, *dst, 256);
  recording.submit();
  b.download(*dst, got.data(), 256);
  EXPECT_EQ(got, data);
}

ErrorCode code_of(const std::function<void()>& f, std::string* message) {
  try {
    f();
  } catch (const Error& e) {
    *message = e.what();
    return e.code();
  }
  ADD_FAILURE() << "no error";
  return ErrorCode::InvalidArgument;
}

TEST(DeviceFaults, OutOfDeviceMemoryIsAnErrorAndTheBackendGoesOn) {
  VKP_REQUIRE_VULKAN(vulkan);
  expect_usable(*vulkan);
  const int64_t objects = vulkan->usage().device_objects;
  std::string message;
  {
    const vk::ScopedFault oom({"vkAllocateMemory", VK_ERROR_OUT_OF_DEVICE_MEMORY});
    // Larger than any block the allocator holds, so that it must ask the driver.
    EXPECT_EQ(code_of([&] { (void)vulkan->create_buffer(size_t{300} << 20); }, &message), ErrorCode::OutOfDeviceMemory);
  }
  EXPECT_NE(message.find("vkAllocateMemory"), std::string::npos) << message;
  EXPECT_NE(message.find("VK_ERROR_OUT_OF_DEVICE_MEMORY"), std::string::npos) << message;
  EXPECT_EQ(vulkan->usage().device_objects, objects) << "the failed buffer left nothing behind";
  expect_usable(*vulkan);
}

TEST(DeviceFaults, ALostDeviceIsReportedAtTheFrameAndTheBackendIsNotLeftInAFrame) {
  VKP_REQUIRE_VULKAN(vulkan);
  std::string message;
  for (const char* call : {"vkWaitForFences", "vkQueueSubmit"}) {
    {
      const vk::ScopedFault lost({call, VK_ERROR_DEVICE_LOST});
      EXPECT_EQ(code_of([&] { expect_usable(*vulkan); }, &message), ErrorCode::DeviceLost) << call;
    }
    EXPECT_NE(message.find(call), std::string::npos) << message;
    EXPECT_FALSE(vulkan->in_frame());
    expect_usable(*vulkan);
  }
}

TEST(DeviceFaults, ADriverWithoutAFeatureIsUnsupportedAndAutoFallsBackToTheCpu) {
  VKP_REQUIRE_VULKAN(vulkan);
  const vk::ScopedFault missing({"vkCreateDevice", VK_ERROR_FEATURE_NOT_PRESENT, 0, 2});
  std::string message;
  EXPECT_EQ(code_of([] { (void)create_backend(BackendKind::Vulkan); }, &message), ErrorCode::Unsupported);
  EXPECT_NE(message.find("VK_ERROR_FEATURE_NOT_PRESENT"), std::string::npos) << message;
  const BackendInfo info = create_backend(BackendKind::Auto).info;
  EXPECT_EQ(info.kind, BackendKind::Cpu);
  EXPECT_NE(info.fallback_reason.find("VK_ERROR_FEATURE_NOT_PRESENT"), std::string::npos) << info.fallback_reason;
}

// A cache file cut short, or overwritten with another file's bytes, is ignored and replaced.
TEST(DeviceFaults, ACorruptPipelineCacheFileIsIgnoredAndRewritten) {
  VKP_REQUIRE_VULKAN(shared);
  auto& vk = dynamic_cast<VulkanBackend&>(*shared);
  const auto path = test::temp_dir("corrupt_cache") / "cache.bin";
  { vk::PipelineCache first(vk.vk_device(), path); }
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GE(bytes.size(), 16u);
  for (const std::string& bad : {bytes.substr(0, 10), std::string(bytes.size(), '\xff'), std::string()}) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bad;
    {
      vk::PipelineCache cache(vk.vk_device(), path);
      EXPECT_FALSE(cache.loaded_from_disk()) << bad.size() << " bytes";
    }
    vk::PipelineCache again(vk.vk_device(), path);
    EXPECT_TRUE(again.loaded_from_disk()) << "rewritten whole";
  }
}

// Two users of one cache file (two backends here; two processes write the same way, a temporary
// file of their own renamed into place) never leave a torn file.
TEST(DeviceFaults, TwoUsersOfOneCacheFileLeaveAWholeOne) {
  VKP_REQUIRE_VULKAN(shared);
  auto& vk = dynamic_cast<VulkanBackend&>(*shared);
  const auto path = test::temp_dir("shared_cache") / "cache.bin";
  vk::PipelineCache a(vk.vk_device(), path), b(vk.vk_device(), path);
  std::thread ta([&] { for (int i = 0; i < 50; ++i) a.save(); });
  std::thread tb([&] { for (int i = 0; i < 50; ++i) b.save(); });
  ta.join();
  tb.join();
  vk::PipelineCache reader(vk.vk_device(), path);
  EXPECT_TRUE(reader.loaded_from_disk());
}

const std::string& office() { return test::small_office_dataset(); }

// The scheduler re-creates a lost device's backend and detectors and goes on from the next frame.
TEST(DeviceFaults, TheSchedulerGoesOnAfterALostDevice) {
  VKP_REQUIRE_VULKAN(vulkan);
  scheduler::SchedulerOptions o;
  o.in_flight = 2;
  o.make_backend = [] { return create_backend(BackendKind::Vulkan).backend; };
  o.detector.model_path = std::string(VKP_SOURCE_DIR) + "/models/rdsf.json";
  const vk::ScopedFault lost({"vkWaitForFences", VK_ERROR_DEVICE_LOST, 5, 1});
  const scheduler::RunResult r = scheduler::run_streams({{office()}}, o);
  EXPECT_EQ(r.telemetry.at("device_resets"), 1);
  const size_t lost_frames = r.telemetry.at("frames_lost_to_devices").get<size_t>();
  EXPECT_GE(lost_frames, 1u);
  EXPECT_LE(lost_frames, 2u);
  EXPECT_EQ(r.tracks.frames.size() + lost_frames, 12u);
}

// A device that is lost at every frame is not recovered from for ever: the run stops with the error.
TEST(DeviceFaults, ADeviceLostAgainAndAgainStopsTheRun) {
  VKP_REQUIRE_VULKAN(vulkan);
  scheduler::SchedulerOptions o;
  o.make_backend = [] { return create_backend(BackendKind::Vulkan).backend; };
  o.detector.model_path = std::string(VKP_SOURCE_DIR) + "/models/rdsf.json";
  const vk::ScopedFault lost({"vkWaitForFences", VK_ERROR_DEVICE_LOST, 0, 1000});
  std::string message;
  EXPECT_EQ(code_of([&] { (void)scheduler::run_streams({{office()}}, o); }, &message), ErrorCode::DeviceLost);
}

}  // namespace
}  // namespace vkp
