// Where the library's messages go. vkpeople never prints: what a user may want to see (a
// fallback to the CPU backend, intrinsics recovered from a cloud, validation-layer messages)
// goes to the callback set here, and nowhere when none is set (the default).
#pragma once
#include <functional>
#include <string_view>

namespace vkp {

enum class LogLevel { Debug, Info, Warning, Error };

const char* to_string(LogLevel level);  // "debug", "info", "warning", "error"

// Called from the thread that logs; may be called from several threads at once, so it must be
// thread-safe. Messages are one line, without a trailing newline.
using LogCallback = std::function<void(LogLevel level, std::string_view message)>;

// Replaces the callback for the whole process; an empty callback silences the library.
void set_log_callback(LogCallback callback);

}  // namespace vkp
