// The CPU backend's one pool of threads, which every kernel splits its work over. A split is a
// pure function of the item count, the grain and the pool's size, and every kernel computes each
// output element from its inputs alone (or adds integers, whose order does not matter), so the
// results are the same bits for any number of threads.
#pragma once
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace vkp::cpu {

class ThreadPool {
 public:
  // `threads` counts the calling thread too: 1 runs everything inline on the caller;
  // 0 = std::thread::hardware_concurrency() (1 where that is unknown).
  explicit ThreadPool(unsigned threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned size() const { return size_; }

  // How many chunks parallel_for cuts n items into: min(size() * per_thread, ceil(n / grain)),
  // at least 1. per_thread > 1 where items cost unequal amounts (windows that the cascade
  // rejects early): threads take the next chunk as they finish one.
  size_t chunks(size_t n, size_t grain, size_t per_thread = 1) const;

  // body(begin, end) over [0, n) cut into chunks() contiguous ranges of near-equal length, run
  // on the pool and the caller; returns when all are done. The first exception a chunk throws is
  // rethrown here after the others finish. A call from inside a chunk (nested), or while another
  // thread's call is running, runs its chunks itself, in order.
  void parallel_for(size_t n, size_t grain, const std::function<void(size_t begin, size_t end)>& body,
                    size_t per_thread = 1);

  // body(chunk, begin, end): the same, with the chunk's index (0 .. chunks()-1) for per-chunk scratch.
  void parallel_chunks(size_t n, size_t grain, const std::function<void(size_t chunk, size_t begin, size_t end)>& body,
                       size_t per_thread = 1);

 private:
  void worker();
  void run_chunks();

  unsigned size_;
  std::vector<std::thread> threads_;
  std::mutex call_;  // one parallel call at a time
  std::mutex m_;
  std::condition_variable wake_, done_;
  // The running job, guarded by m_.
  const std::function<void(size_t, size_t, size_t)>* job_ = nullptr;
  size_t n_ = 0, chunks_ = 0, next_ = 0, finished_ = 0;
  unsigned long generation_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

// What the kernels call: the pool's parallel_for, or body(0, n) on the caller when there is no
// pool (the kernels' functions called directly, as the tests and the trainer do).
inline void parallel_for(ThreadPool* pool, size_t n, size_t grain, const std::function<void(size_t, size_t)>& body,
                         size_t per_thread = 1) {
  if (pool != nullptr)
    pool->parallel_for(n, grain, body, per_thread);
  else if (n > 0)
    body(0, n);
}

// Rows per chunk for an image kernel: enough rows for about `pixels` pixels, so that a small
// image runs as one chunk on the caller instead of waking threads for microseconds of work.
inline size_t rows_grain(int width, size_t pixels = 2048) {
  return width > 0 ? std::max<size_t>(1, pixels / static_cast<size_t>(width)) : 1;
}

}  // namespace vkp::cpu
