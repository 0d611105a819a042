#include "host/scheduler/process_usage.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace vkp::scheduler {

ProcessUsage process_usage() {
  ProcessUsage u;
  std::ifstream statm("/proc/self/statm");  // total and resident size, in pages
  int64_t total = 0, resident = 0;
  if (statm >> total >> resident) u.resident_kib = resident * (sysconf(_SC_PAGESIZE) / 1024);
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator("/proc/self/fd", ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec))
    ++u.open_files;
  return u;
}

}  // namespace vkp::scheduler
