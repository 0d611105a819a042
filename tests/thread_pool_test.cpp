// The CPU backend's thread pool (kernels_cpu/thread_pool.h): how it cuts work into chunks, that
// every item runs once, that chunks really run at the same time, and that errors come back.
// Every kernel's results across pool sizes are compared in the equivalence suites
// (expect_equivalent runs each case with kCpuThreadCounts threads).
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "kernels_cpu/cpu_backend.h"
#include "kernels_cpu/thread_pool.h"

namespace vkp {
namespace {

TEST(ThreadPool, ChunksFollowGrainAndSize) {
  cpu::ThreadPool pool(5);
  EXPECT_EQ(pool.size(), 5u);
  EXPECT_EQ(pool.chunks(0, 1), 1u);
  EXPECT_EQ(pool.chunks(3, 1), 3u);
  EXPECT_EQ(pool.chunks(100, 1), 5u);
  EXPECT_EQ(pool.chunks(100, 30), 4u);
  EXPECT_EQ(pool.chunks(100, 1, 8), 40u);
  EXPECT_EQ(cpu::ThreadPool(0).size(), std::max(1u, std::thread::hardware_concurrency()));
}

TEST(ThreadPool, EveryItemRunsOnceInContiguousChunks) {
  for (unsigned threads : {1u, 2u, 5u}) {
    cpu::ThreadPool pool(threads);
    for (size_t n : {size_t{1}, size_t{7}, size_t{1000}}) {
      std::vector<std::atomic<int>> seen(n);
      std::atomic<size_t> chunks{0};
      pool.parallel_chunks(n, 1, [&](size_t, size_t b, size_t e) {
        ASSERT_LT(b, e);
        ++chunks;
        for (size_t i = b; i < e; ++i) ++seen[i];
      });
      for (size_t i = 0; i < n; ++i) EXPECT_EQ(seen[i].load(), 1) << threads << " threads, n " << n << ", item " << i;
      EXPECT_EQ(chunks.load(), pool.chunks(n, 1));
    }
  }
}

TEST(ThreadPool, ChunksRunAtTheSameTime) {
  // Each of two chunks waits for the other to start: it only ends if a second thread runs one.
  cpu::ThreadPool pool(2);
  std::atomic<int> started{0};
  std::atomic<bool> both{true};
  pool.parallel_for(2, 1, [&](size_t, size_t) {
    ++started;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (started.load() < 2)
      if (std::chrono::steady_clock::now() > until) {
        both = false;
        return;
      }
  });
  EXPECT_TRUE(both) << "the second chunk never ran beside the first";
}

TEST(ThreadPool, AChunksExceptionReachesTheCaller) {
  cpu::ThreadPool pool(3);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.parallel_for(9, 1,
                                 [&](size_t b, size_t) {
                                   ++ran;
                                   if (b == 0) throw std::runtime_error("chunk 0");
                                 }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 3);
  // and the pool still works
  std::atomic<int> after{0};
  pool.parallel_for(3, 1, [&](size_t, size_t) { ++after; });
  EXPECT_EQ(after.load(), 3);
}

TEST(ThreadPool, ANestedCallRunsInline) {
  cpu::ThreadPool pool(2);
  std::atomic<int> inner{0};
  pool.parallel_for(2, 1, [&](size_t, size_t) { pool.parallel_for(4, 1, [&](size_t b, size_t e) { inner += int(e - b); }); });
  EXPECT_EQ(inner.load(), 8);
}

TEST(ThreadPool, TheBackendSaysItsThreads) {
  EXPECT_EQ(CpuBackend(3).threads(), 3u);
  EXPECT_EQ(CpuBackend(1).device().description, "cpu: reference kernels, 1 thread");
  EXPECT_EQ(CpuBackend(2).device().description, "cpu: reference kernels, 2 threads");
}

}  // namespace
}  // namespace vkp
