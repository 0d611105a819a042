// The reference backend: every kernel of engine/kernels/backend.h on the host, run as it is
// recorded, each split over the backend's one thread pool (kernels_cpu/thread_pool.h).
#pragma once
#include <memory>
#include <vector>

#include "engine/kernels/backend.h"
#include "kernels_cpu/thread_pool.h"

namespace vkp {
namespace cpu_internal {
class BufferCensus;
}

class CpuBackend final : public Backend {
 public:
  // `threads`: the pool's size, the calling thread included; 0 = hardware_concurrency.
  explicit CpuBackend(unsigned threads = 0);

  unsigned threads() const { return pool_.size(); }
  DeviceInfo device() const override;
  BackendUsage usage() const override;
  std::unique_ptr<Buffer> create_buffer(size_t bytes) override;

 protected:
  void run_upload(Buffer& dst, const void* src, size_t bytes, size_t offset) override;
  void run_download(const Buffer& src, void* dst, size_t bytes, size_t offset) override;
  void run_begin_frame() override;
  void run_submit() override;
  std::vector<KernelTime> run_wait() override;
  void run_abort_frame() noexcept override;
  VKP_KERNELS(VKP_KERNEL_RUN_OVERRIDE)

 private:
  // Runs one kernel now and records its wall time under its name.
  template <class F>
  void timed(const char* kernel, F&& run);

  std::vector<KernelTime> times_;
  cpu::ThreadPool pool_;
  std::shared_ptr<cpu_internal::BufferCensus> census_;
};

}  // namespace vkp
