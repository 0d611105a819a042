// The one exception type of vkpeople: a message that names what was wrong and where.
#pragma once
#include <stdexcept>
#include <string>

namespace vkp {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws Error("context: what") when cond is false; keeps checks one line long.
inline void require(bool cond, const std::string& what) {
  if (!cond) throw Error(what);
}

}  // namespace vkp
