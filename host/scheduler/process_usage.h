// What this process holds, from /proc/self: a long run checks that it stops growing.
#pragma once
#include <cstdint>

namespace vkp::scheduler {

struct ProcessUsage {
  int64_t resident_kib = 0;  // resident set size
  int64_t open_files = 0;    // file descriptors
};

// Zeros where /proc is not mounted.
ProcessUsage process_usage();

}  // namespace vkp::scheduler
