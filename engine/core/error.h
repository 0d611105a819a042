// Error (include/vkpeople/error.hpp) and the one-line check the library writes its checks with.
#pragma once
#include <string>

#include <vkpeople/error.hpp>

namespace vkp {

// Throws Error("context: what", code) when cond is false; keeps checks one line long.
inline void require(bool cond, const std::string& what, ErrorCode code = ErrorCode::InvalidArgument) {
  if (!cond) throw Error(what, code);
}

// The same for what a file says or fails to say: a missing, unreadable or malformed file.
inline void require_io(bool cond, const std::string& what) { require(cond, what, ErrorCode::Io); }
inline Error io_error(const std::string& what) { return Error(what, ErrorCode::Io); }

}  // namespace vkp
