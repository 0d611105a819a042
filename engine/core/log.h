// How library code speaks: through the callback of include/vkpeople/log.hpp, never to a stream.
#pragma once
#include <string_view>

#include <vkpeople/log.hpp>

namespace vkp {

// Hands the message to the callback set by set_log_callback; does nothing when none is set.
void log_message(LogLevel level, std::string_view message);

}  // namespace vkp
