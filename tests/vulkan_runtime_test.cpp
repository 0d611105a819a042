// The Vulkan runtime under the backend: validation reporting, device choice, memory, pipeline
// cache, barriers, timestamps, and the argument checks both backends share.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/core/error.h"
#include "host/backend_factory.h"
#include "host/vulkan/buffer.h"
#include "host/vulkan/command_recorder.h"
#include "host/vulkan/device.h"
#include "host/vulkan/instance.h"
#include "host/vulkan/memory_allocator.h"
#include "host/vulkan/pipeline_cache.h"
#include "host/vulkan_backend.h"
#include "test_support.h"

namespace vkp {
namespace {

vk::PhysicalDeviceInfo fake_device(int index, VkPhysicalDeviceType type, bool compute = true) {
  vk::PhysicalDeviceInfo d;
  d.index = index;
  d.properties.deviceType = type;
  std::snprintf(d.properties.deviceName, sizeof d.properties.deviceName, "fake%d", index);
  if (compute) d.compute_family = 0;
  return d;
}

TEST(VulkanDeviceChoice, PrefersDiscreteThenIntegratedThenVirtualThenCpu) {
  std::vector<vk::PhysicalDeviceInfo> devices = {fake_device(0, VK_PHYSICAL_DEVICE_TYPE_CPU),
                                                 fake_device(1, VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU),
                                                 fake_device(2, VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU),
                                                 fake_device(3, VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU)};
  EXPECT_EQ(vk::choose_device(devices, std::nullopt), 3u);
  devices.pop_back();
  EXPECT_EQ(vk::choose_device(devices, std::nullopt), 2u);
  devices.pop_back();
  EXPECT_EQ(vk::choose_device(devices, std::nullopt), 1u);
  devices.pop_back();
  EXPECT_EQ(vk::choose_device(devices, std::nullopt), 0u);
}

TEST(VulkanDeviceChoice, HonoursTheRequestedIndexAndRejectsBadOnes) {
  const std::vector<vk::PhysicalDeviceInfo> devices = {fake_device(0, VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU),
                                                       fake_device(1, VK_PHYSICAL_DEVICE_TYPE_CPU),
                                                       fake_device(2, VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, false)};
  EXPECT_EQ(vk::choose_device(devices, 1), 1u);
  EXPECT_THROW(vk::choose_device(devices, 2), Error);  // no compute queue
  try {
    vk::choose_device(devices, 7);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("VulkanOptions::device_index 7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(vk::choose_device({}, std::nullopt), Error);
}

TEST(VulkanRuntime, ValidationLayerErrorsAreCounted) {
  VKP_REQUIRE_VULKAN(shared);
  // A deliberate misuse on an instance of its own: a buffer of size 0 is invalid usage.
  vk::Instance instance(vk::InstanceOptions{true, false});
  auto devices = vk::describe_devices(instance);
  vk::Device device(instance, devices.at(vk::choose_device(devices, std::nullopt)));
  const uint64_t before = vk::Instance::process_validation_errors();
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  if (vkCreateBuffer(device.handle(), &info, nullptr, &buffer) == VK_SUCCESS && buffer != VK_NULL_HANDLE)
    vkDestroyBuffer(device.handle(), buffer, nullptr);
  const uint64_t caused = vk::Instance::process_validation_errors() - before;
  test::add_expected_validation_errors(caused);
  EXPECT_GE(caused, 1u) << "the validation layer did not report a zero-sized buffer";
  EXPECT_EQ(instance.validation_errors(), caused);
}

TEST(VulkanRuntime, AllocatorReusesFreedMemory) {
  VKP_REQUIRE_VULKAN(shared);
  auto& vk = dynamic_cast<VulkanBackend&>(*shared);
  vk::MemoryAllocator alloc(vk.vk_device(), true);
  {
    std::vector<std::unique_ptr<vk::DeviceBuffer>> bufs;
    for (size_t bytes : {4u, 1000u, 65536u, 3u << 20, 20u << 20, 1u})
      bufs.push_back(std::make_unique<vk::DeviceBuffer>(vk.vk_device(), alloc, bytes, vk::MemoryUse::Device));
    EXPECT_GE(alloc.bytes_in_use(), (23u << 20) + 65536u + 1000u);
  }
  EXPECT_EQ(alloc.bytes_in_use(), 0u);
  const auto reserved = alloc.bytes_reserved();
  for (int i = 0; i < 100; ++i) vk::DeviceBuffer b(vk.vk_device(), alloc, 1u << 20, vk::MemoryUse::Device);
  EXPECT_EQ(alloc.bytes_reserved(), reserved) << "freed ranges were not reused";
}

TEST(VulkanRuntime, PipelineCacheRoundTripsAndIgnoresForeignFiles) {
  VKP_REQUIRE_VULKAN(shared);
  auto& vk = dynamic_cast<VulkanBackend&>(*shared);
  const auto path = test::temp_dir("pipeline_cache") / "cache.bin";
  {
    std::ofstream(path) << "not a pipeline cache";
    vk::PipelineCache garbage(vk.vk_device(), path);
    EXPECT_FALSE(garbage.loaded_from_disk());
  }  // saves a real one on destruction
  vk::PipelineCache reloaded(vk.vk_device(), path);
  EXPECT_TRUE(reloaded.loaded_from_disk());
}

TEST(VulkanRuntime, BarriersOnlyBetweenDependentKernels) {
  VKP_REQUIRE_VULKAN(shared);
  auto& vk = dynamic_cast<VulkanBackend&>(*shared);
  auto a = vk.create_buffer(1024), b = vk.create_buffer(1024), c = vk.create_buffer(1024), d = vk.create_buffer(1024);
  std::vector<uint32_t> data(256);
  for (uint32_t i = 0; i < 256; ++i) data[i] = i * 7;
  vk.upload(*a, data.data(), 1024);
  vk.begin_frame().submit();  // flush the upload: on the staging path it is a recorded copy into `a`
  const auto before = vk.recorder().barriers_recorded();
  Frame recording = vk.begin_frame();
  vk.copy_buffer(*a, *b, 1024);  // independent of the next one
  vk.copy_buffer(*a, *c, 1024);
  EXPECT_EQ(vk.recorder().barriers_recorded(), before);
  vk.copy_buffer(*b, *d, 1024);  // reads what the first wrote
  EXPECT_EQ(vk.recorder().barriers_recorded(), before + 1);
  recording.submit();
  std::vector<uint32_t> out(256);
  vk.download(*d, out.data(), 1024);
  EXPECT_EQ(out, data);
}

TEST(BackendChecks, BadCallsAreRejectedAlikeOnBothBackends) {
  VKP_REQUIRE_VULKAN(vulkan);
  for (Backend* backend : {&test::cpu_backend(), vulkan}) {
    auto small = backend->create_buffer(16);
    auto big = backend->create_buffer(1 << 16);
    std::vector<char> host(64);
    EXPECT_THROW(backend->upload(*small, host.data(), 17), Error);
    EXPECT_THROW(backend->depth_quantize(*big, *big, {16, {}}), Error) << "outside a frame";
    Frame recording = backend->begin_frame();
    EXPECT_THROW((void)backend->begin_frame(), Error);
    EXPECT_THROW(backend->depth_quantize(*big, *small, {1000, {}}), Error) << "bins too small";
    EXPECT_THROW(backend->depth_quantize(*big, *big, {16, {0, 0.0f, 0.3f}}), Error) << "zero bins";
    EXPECT_THROW(backend->integral_histogram(*big, *small, {64, 64, 25}), Error) << "output too small";
    EXPECT_THROW(backend->copy_buffer(*big, *small, 32), Error);
    EXPECT_THROW(backend->copy_buffer(*big, *big, 6), Error) << "not a multiple of 4";
    EXPECT_THROW(backend->download(*small, host.data(), 4), Error) << "inside a frame";
    recording.submit();
    EXPECT_THROW(recording.submit(), Error);
  }
}

// usage() counts what a backend holds: a buffer made is counted until it is destroyed, and a
// frame run and finished leaves the Vulkan device with the objects it had (pools and pipelines
// are made once, then reused).
TEST(BackendChecks, UsageCountsLiveBuffersAndObjects) {
  VKP_REQUIRE_VULKAN(vulkan);
  const BackendUsage cpu_before = test::cpu_backend().usage();
  {
    auto b = test::cpu_backend().create_buffer(1000);
    EXPECT_EQ(test::cpu_backend().usage().buffers, cpu_before.buffers + 1);
    EXPECT_EQ(test::cpu_backend().usage().buffer_bytes, cpu_before.buffer_bytes + 1000);
  }
  EXPECT_EQ(test::cpu_backend().usage().buffers, cpu_before.buffers);
  const auto run_copy = [&] {
    auto src = vulkan->create_buffer(256), dst = vulkan->create_buffer(256);
    Frame recording = vulkan->begin_frame();
    vulkan->copy_buffer(*src, *dst, 256);
    recording.submit();
  };
  run_copy();  // the first run makes the pipeline and the descriptor pool
  const int64_t settled = vulkan->usage().device_objects;
  EXPECT_GT(settled, 0);
  {
    auto b = vulkan->create_buffer(1 << 20);
    EXPECT_GE(vulkan->usage().device_objects, settled + 1) << "a buffer, and maybe a memory block";
  }
  for (int i = 0; i < 5; ++i) run_copy();
  EXPECT_EQ(vulkan->usage().device_objects, settled);
}

// backend.h promises an upload takes effect before kernels recorded after it, not before.
TEST(BackendChecks, UploadInsideAFrameDoesNotReachEarlierKernels) {
  VKP_REQUIRE_VULKAN(vulkan);
  for (Backend* backend : {&test::cpu_backend(), vulkan}) {
    auto src = backend->create_buffer(64), first = backend->create_buffer(64), second = backend->create_buffer(64);
    const std::vector<uint32_t> a(16, 0xAAAAAAAAu), b(16, 0xBBBBBBBBu);
    backend->upload(*src, a.data(), 64);
    Frame recording = backend->begin_frame();
    backend->copy_buffer(*src, *first, 64);
    backend->upload(*src, b.data(), 64);
    backend->copy_buffer(*src, *second, 64);
    recording.submit();
    std::vector<uint32_t> got(16);
    backend->download(*first, got.data(), 64);
    EXPECT_EQ(got, a) << backend->device().name;
    backend->download(*second, got.data(), 64);
    EXPECT_EQ(got, b) << backend->device().name;
  }
}

// An exception between begin_frame and submit drops the frame's recorded work, and the backend
// runs the next frame as if the failed one had never been opened.
TEST(BackendChecks, ExceptionMidFrameLeavesTheBackendUsable) {
  VKP_REQUIRE_VULKAN(vulkan);
  for (Backend* backend : {&test::cpu_backend(), vulkan}) {
    auto src = backend->create_buffer(256), dst = backend->create_buffer(256), small = backend->create_buffer(16);
    std::vector<uint32_t> data(64);
    for (uint32_t i = 0; i < 64; ++i) data[i] = i * 2654435761u;
    const std::vector<uint32_t> zeros(64, 0);
    backend->upload(*dst, zeros.data(), 256);
    backend->upload(*src, data.data(), 256);
    try {
      Frame recording = backend->begin_frame();
      backend->copy_buffer(*src, *dst, 256);          // recorded, then abandoned
      backend->copy_buffer(*src, *small, 256);        // throws: small holds 16 bytes
      recording.submit();
      ADD_FAILURE() << backend->device().name << ": the bad copy did not throw";
    } catch (const Error&) {
    }
    EXPECT_FALSE(backend->in_frame()) << backend->device().name;
    std::vector<uint32_t> got(64);
    backend->download(*dst, got.data(), 256);
    if (backend == vulkan) {
      EXPECT_EQ(got, zeros) << "the abandoned copy must not run";
    }
    Frame recording = backend->begin_frame();
    backend->copy_buffer(*src, *dst, 256);
    const auto times = recording.submit();
    ASSERT_EQ(times.size(), 1u) << backend->device().name << ": the abandoned kernel leaked into the next frame";
    backend->download(*dst, got.data(), 256);
    EXPECT_EQ(got, data) << backend->device().name;
  }
}

// submit_async returns while the device works; wait() gives the same times and results.
TEST(BackendChecks, AsyncSubmitWaitsOnce) {
  VKP_REQUIRE_VULKAN(vulkan);
  for (Backend* backend : {&test::cpu_backend(), vulkan}) {
    auto src = backend->create_buffer(1 << 20), dst = backend->create_buffer(1 << 20);
    std::vector<uint32_t> data(1 << 18, 0x5A5A5A5Au);
    backend->upload(*src, data.data(), 1 << 20);
    Frame recording = backend->begin_frame();
    backend->copy_buffer(*src, *dst, 1 << 20);
    PendingFrame pending = recording.submit_async();
    EXPECT_FALSE(backend->in_frame());
    EXPECT_EQ(pending.wait().size(), 1u) << backend->device().name;
    EXPECT_TRUE(pending.wait().empty()) << "a second wait has nothing left to give";
    std::vector<uint32_t> got(data.size());
    backend->download(*dst, got.data(), 1 << 20);
    EXPECT_EQ(got, data) << backend->device().name;
  }
}

TEST(BackendChecks, ShapesThatWouldOverflowAreRejected) {
  VKP_REQUIRE_VULKAN(vulkan);
  for (Backend* backend : {&test::cpu_backend(), vulkan}) {
    auto buf = backend->create_buffer(1024);
    Frame recording = backend->begin_frame();
    EXPECT_THROW(backend->rect_histogram(*buf, {2147483647, 2147483647, 4}, *buf, 1, *buf), Error);
    EXPECT_THROW(backend->integral_histogram(*buf, *buf, {70000, 2, 1}), Error);
    recording.submit();
  }
  EXPECT_THROW((DepthBinning{64, 0.0f, 1e-39f}.validate()), Error) << "denormal width";
  EXPECT_THROW((DepthBinning{64, 3e38f, 1e37f}.validate()), Error) << "edges overflow";
}

TEST(BackendChecks, BuffersOfAnotherBackendAreRefused) {
  VKP_REQUIRE_VULKAN(vulkan);
  auto cpu_buf = test::cpu_backend().create_buffer(64);
  auto vk_buf = vulkan->create_buffer(64);
  {
    Frame recording = vulkan->begin_frame();
    EXPECT_THROW(vulkan->copy_buffer(*cpu_buf, *vk_buf, 64), Error);
    recording.submit();
  }
  Frame recording = test::cpu_backend().begin_frame();
  EXPECT_THROW(test::cpu_backend().copy_buffer(*vk_buf, *cpu_buf, 64), Error);
  recording.submit();
}

TEST(VulkanRuntime, BadWorkGroupSizeIsAnError) {
  VKP_REQUIRE_VULKAN(shared);
  VulkanOptions options;
  options.local_size = 1u << 16;
  EXPECT_THROW(VulkanBackend{options}, Error);
}

TEST(BackendFactory, NamesAndFallback) {
  EXPECT_EQ(make_backend({"cpu", std::nullopt, false})->device().name, "cpu");
  EXPECT_THROW(make_backend({"gpu", std::nullopt, false}), Error);
  EXPECT_THROW(make_backend({"vulkan", 99, false}), Error);  // no such device: an error, not a fallback
  EXPECT_NE(make_backend({"auto", std::nullopt, false}), nullptr);
}

}  // namespace
}  // namespace vkp
