// Splits [0, n) into `threads` contiguous ranges and runs body(begin, end) on each, the last on
// the calling thread. Kernels whose items are independent use it; the split never changes what
// an item computes, so results do not depend on the thread count.
#pragma once
#include <algorithm>
#include <thread>
#include <vector>

namespace vkp::cpu {

template <class Body>
void parallel_ranges(int n, int threads, const Body& body) {
  threads = std::clamp(threads, 1, std::max(1, n));
  const int per = (n + threads - 1) / threads;
  std::vector<std::thread> workers;
  for (int t = 0; t + 1 < threads; ++t)
    workers.emplace_back([&, t] { body(std::min(n, t * per), std::min(n, (t + 1) * per)); });
  body(std::min(n, (threads - 1) * per), n);
  for (auto& w : workers) w.join();
}

}  // namespace vkp::cpu
