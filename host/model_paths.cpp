#include "host/model_paths.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace vkp {

std::string default_model_path(const std::string& file_name) {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("VKPEOPLE_MODELS"); env && *env) return (fs::path(env) / file_name).string();
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    const fs::path beside = fs::path(exe).parent_path().parent_path().parent_path() / "models" / file_name;
    std::error_code ec;
    if (fs::exists(beside, ec)) return beside.string();
  }
  return (fs::path("models") / file_name).string();
}

}  // namespace vkp
