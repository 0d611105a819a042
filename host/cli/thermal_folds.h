// `--hold-out K/N` of `train thermal` and `thermal`: which fold of an annotated image set is held out.
#pragma once
#include <string>

namespace vkp::cli {

struct HoldOut {
  int fold = 0, folds = 1;  // folds 1: nothing held out (train) / every image (score)
  bool given = false;
};

// "K/N" with 0 <= K < N <= 100; "" gives {0, 1, false}. Throws Error naming `option`.
HoldOut parse_hold_out(const std::string& text, const std::string& option);

}  // namespace vkp::cli
