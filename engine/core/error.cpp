#include "engine/core/error.h"

namespace vkp {

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument: return "invalid argument";
    case ErrorCode::Io: return "i/o";
    case ErrorCode::Unsupported: return "unsupported";
    case ErrorCode::DeviceLost: return "device lost";
    case ErrorCode::OutOfDeviceMemory: return "out of device memory";
  }
  return "?";
}

}  // namespace vkp
