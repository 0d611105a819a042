#include "engine/core/log.h"

#include <mutex>
#include <utility>

namespace vkp {

namespace {

struct Sink {
  std::mutex mutex;
  LogCallback callback;
};

Sink& sink() {
  static Sink s;
  return s;
}

}  // namespace

const char* to_string(LogLevel level) {
  switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
  }
  return "?";
}

void set_log_callback(LogCallback callback) {
  std::lock_guard lock(sink().mutex);
  sink().callback = std::move(callback);
}

void log_message(LogLevel level, std::string_view message) {
  LogCallback callback;
  {
    // A copy, so that a callback that logs or replaces the callback does not deadlock.
    std::lock_guard lock(sink().mutex);
    callback = sink().callback;
  }
  if (callback) callback(level, message);
}

}  // namespace vkp
