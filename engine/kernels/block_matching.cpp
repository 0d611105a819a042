#include "engine/kernels/block_matching.h"

#include "engine/core/error.h"

namespace vkp {

std::string to_string(MatchCost cost) { return cost == MatchCost::Census ? "census" : "sad"; }

MatchCost match_cost_from_string(const std::string& text, const std::string& what) {
  if (text == "sad") return MatchCost::Sad;
  if (text == "census") return MatchCost::Census;
  throw Error(what + ": expected sad or census, got '" + text + "'");
}

BlockMatchParams default_block_match_params(const ImageShape& shape, int max_disparity) {
  BlockMatchParams p;
  p.shape = shape;
  p.max_disparity = max_disparity;
  return p;
}

}  // namespace vkp
