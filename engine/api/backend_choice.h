// The backend a detector or matcher runs on: the one its params give, else the best one.
#pragma once
#include <memory>

#include <vkpeople/backend.hpp>

namespace vkp {

inline std::shared_ptr<Backend> backend_or_default(const std::shared_ptr<Backend>& given) {
  return given ? given : create_backend(BackendKind::Auto).backend;
}

}  // namespace vkp
