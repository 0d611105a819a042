#include "host/cli/thermal_folds.h"

#include <cstdio>

#include "engine/core/error.h"

namespace vkp::cli {

HoldOut parse_hold_out(const std::string& text, const std::string& option) {
  if (text.empty()) return {};
  int k = -1, n = -1;
  char tail = 0;
  const bool read = std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &tail) == 2;
  require(read && n >= 1 && n <= 100 && k >= 0 && k < n,
          option + ": must be K/N with 0 <= K < N <= 100 (fold K of N), got '" + text + "'");
  return {k, n, true};
}

}  // namespace vkp::cli
