// What every kernels_cpu/cpu_backend*.cpp shares: the host buffer behind a CPU Buffer and the
// timing wrapper of a kernel run. Internal to kernels_cpu/ (the kernel families each define their
// CpuBackend::run_* overrides in their own cpu_backend_<family>.cpp).
#pragma once
#include <memory>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <new>
#include <span>

#include "engine/core/error.h"
#include "kernels_cpu/cpu_backend.h"

namespace vkp::cpu_internal {

// Host memory aligned for any element type a kernel reads through it.
// Live host buffers and their bytes.
class BufferCensus {
 public:
  void add(int64_t buffers, int64_t bytes) {
    buffers_ += buffers;
    bytes_ += bytes;
  }
  int64_t buffers() const { return buffers_.load(); }
  int64_t bytes() const { return bytes_.load(); }

 private:
  std::atomic<int64_t> buffers_{0}, bytes_{0};
};

class HostBuffer final : public Buffer {
 public:
  // census: the backend's count of live buffers and bytes, shared so that a buffer may outlive it.
  HostBuffer(size_t bytes, std::shared_ptr<BufferCensus> census)
      : bytes_(bytes), data_(new (std::align_val_t(64)) std::byte[bytes ? bytes : 1]), census_(std::move(census)) {
    census_->add(1, static_cast<int64_t>(bytes));
  }
  ~HostBuffer() override {
    census_->add(-1, -static_cast<int64_t>(bytes_));
    operator delete[](data_, std::align_val_t(64));
  }
  HostBuffer(const HostBuffer&) = delete;
  HostBuffer& operator=(const HostBuffer&) = delete;

  size_t size() const override { return bytes_; }
  std::byte* data() const { return data_; }
  template <class T>
  std::span<T> as() const {
    return {reinterpret_cast<T*>(data_), bytes_ / sizeof(T)};
  }

 private:
  size_t bytes_;
  std::byte* data_;
  std::shared_ptr<BufferCensus> census_;
};

inline const HostBuffer& host(const Buffer& b) {
  const auto* h = dynamic_cast<const HostBuffer*>(&b);
  require(h != nullptr, "CPU backend: given a buffer made by another backend");
  return *h;
}

}  // namespace vkp::cpu_internal

namespace vkp {

template <class F>
void CpuBackend::timed(const char* kernel, F&& run) {
  const auto t0 = std::chrono::steady_clock::now();
  run();
  const std::chrono::duration<double, std::milli> dt = std::chrono::steady_clock::now() - t0;
  times_.push_back({kernel, dt.count()});
}

}  // namespace vkp
