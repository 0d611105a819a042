#include "kernels_cpu/thread_pool.h"

#include <algorithm>

namespace vkp::cpu {

namespace {
// Set while a thread runs a chunk, so that a nested call runs inline instead of waiting on
// the pool it is part of.
thread_local bool in_chunk = false;

struct ChunkScope {
  bool was = in_chunk;
  ChunkScope() { in_chunk = true; }
  ~ChunkScope() { in_chunk = was; }
};

// Chunk c of k over [0, n): the first n % k chunks get one item more.
void chunk_range(size_t n, size_t k, size_t c, size_t& begin, size_t& end) {
  const size_t base = n / k, extra = n % k;
  begin = c * base + std::min(c, extra);
  end = begin + base + (c < extra ? 1 : 0);
}
}  // namespace

ThreadPool::ThreadPool(unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  size_ = threads;
  threads_.reserve(threads - 1);
  for (unsigned i = 1; i < threads; ++i) threads_.emplace_back([this] { worker(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(m_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
}

size_t ThreadPool::chunks(size_t n, size_t grain, size_t per_thread) const {
  const size_t g = std::max<size_t>(grain, 1);
  return std::max<size_t>(1, std::min<size_t>(size_ * std::max<size_t>(per_thread, 1), (n + g - 1) / g));
}

void ThreadPool::parallel_for(size_t n, size_t grain, const std::function<void(size_t, size_t)>& body,
                              size_t per_thread) {
  parallel_chunks(n, grain, [&](size_t, size_t b, size_t e) { body(b, e); }, per_thread);
}

void ThreadPool::parallel_chunks(size_t n, size_t grain, const std::function<void(size_t, size_t, size_t)>& body,
                                 size_t per_thread) {
  if (n == 0) return;
  const size_t k = chunks(n, grain, per_thread);
  std::unique_lock call(call_, std::defer_lock);
  if (k == 1 || in_chunk || !call.try_lock()) {
    // Inline, with the same chunks, so the output does not depend on who ran it.
    ChunkScope scope;
    for (size_t c = 0; c < k; ++c) {
      size_t b, e;
      chunk_range(n, k, c, b, e);
      body(c, b, e);
    }
    return;
  }
  {
    std::lock_guard lock(m_);
    job_ = &body;
    n_ = n;
    chunks_ = k;
    next_ = 0;
    finished_ = 0;
    error_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  run_chunks();
  std::unique_lock lock(m_);
  done_.wait(lock, [&] { return finished_ == chunks_; });
  job_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void ThreadPool::run_chunks() {
  ChunkScope scope;
  for (;;) {
    size_t c, n, k;
    const std::function<void(size_t, size_t, size_t)>* job;
    {
      std::lock_guard lock(m_);
      if (job_ == nullptr || next_ >= chunks_) return;
      c = next_++;
      n = n_;
      k = chunks_;
      job = job_;
    }
    size_t b, e;
    chunk_range(n, k, c, b, e);
    std::exception_ptr failed;
    try {
      (*job)(c, b, e);
    } catch (...) {
      failed = std::current_exception();
    }
    bool last;
    {
      std::lock_guard lock(m_);
      if (failed && !error_) error_ = failed;
      last = ++finished_ == chunks_;
    }
    if (last) done_.notify_all();
  }
}

void ThreadPool::worker() {
  unsigned long seen = 0;
  for (;;) {
    {
      std::unique_lock lock(m_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    run_chunks();
  }
}

}  // namespace vkp::cpu
