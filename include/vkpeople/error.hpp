// The one exception type of vkpeople. Its message names what was wrong and where: the file, the
// parameter (`DetectorParams::model_path: ...`) or the device limit; its code says what kind of
// failure it is, so that a program can act on it without parsing the message.
#pragma once
#include <stdexcept>
#include <string>

namespace vkp {

enum class ErrorCode {
  InvalidArgument,    // a parameter, frame or buffer the call cannot take (the default)
  Io,                 // a file that is missing, unreadable, malformed or cannot be written
  Unsupported,        // the request is valid but not available here (no Vulkan device, a missing sensor)
  DeviceLost,         // the Vulkan device stopped answering (VK_ERROR_DEVICE_LOST); recreate the backend
  OutOfDeviceMemory,  // the device has no room for the buffers the call needs
};

const char* to_string(ErrorCode code);  // "invalid argument", "i/o", ...

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, ErrorCode code = ErrorCode::InvalidArgument)
      : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace vkp
