// Argument checks of the census and semi-global matching kernels (engine/kernels/backend.h, fenced
// section "stereo: census transform and semi-global matching").
#include <limits>
#include <string>

#include "engine/kernels/backend.h"
#include "engine/kernels/backend_checks.h"
#include "engine/core/error.h"
#include "engine/kernels/census.h"

namespace vkp {

using checks::check_image_shape;
using checks::require_bytes;

namespace {

void check_disparities(int disparities, const std::string& kernel) {
  require(disparities >= 4 && disparities <= kSgmMaxDisparities && disparities % 4 == 0,
          kernel + ": disparities must be a multiple of 4 in [4, " + std::to_string(kSgmMaxDisparities) + "], got " +
              std::to_string(disparities));
}

// The volumes' words must be countable in uint32 invocations (push constants).
void check_volume(const ImageShape& s, int disparities, const std::string& kernel) {
  check_image_shape(s, kernel);
  check_disparities(disparities, kernel);
  require(sgm_sum_bytes(s.pixels(), disparities) / 4 <= std::numeric_limits<uint32_t>::max(),
          kernel + ": " + std::to_string(s.width) + "x" + std::to_string(s.height) + "x" +
              std::to_string(disparities) + " volume exceeds 2^32 words");
}

}  // namespace

void Backend::census_transform(const Buffer& image, Buffer& codes, const ImageShape& shape) {
  require_frame("census_transform");
  check_image_shape(shape, "census_transform");
  require_bytes(image, gray_bytes(shape.pixels()), "census_transform image");
  require_bytes(codes, census_bytes(shape.pixels()), "census_transform codes");
  run_census_transform(image, codes, shape);
}

void Backend::sgm_cost(const Buffer& census_left, const Buffer& census_right, Buffer& cost, const SgmCostParams& p) {
  require_frame("sgm_cost");
  check_volume(p.shape, p.disparities, "sgm_cost");
  require_bytes(census_left, census_bytes(p.shape.pixels()), "sgm_cost left census");
  require_bytes(census_right, census_bytes(p.shape.pixels()), "sgm_cost right census");
  require_bytes(cost, sgm_cost_bytes(p.shape.pixels(), p.disparities), "sgm_cost cost volume");
  run_sgm_cost(census_left, census_right, cost, p);
}

void Backend::sgm_aggregate(const Buffer& cost, Buffer& sum, const SgmAggregateParams& p) {
  require_frame("sgm_aggregate");
  check_volume(p.shape, p.disparities, "sgm_aggregate");
  require(p.paths == 4 || p.paths == 8, "sgm_aggregate: paths must be 4 or 8, got " + std::to_string(p.paths));
  require(p.p1 >= 0 && p.p1 <= p.p2 && p.p2 <= kSgmMaxP2,
          "sgm_aggregate: penalties need 0 <= P1 <= P2 <= " + std::to_string(kSgmMaxP2) + ", got P1 = " +
              std::to_string(p.p1) + ", P2 = " + std::to_string(p.p2));
  require_bytes(cost, sgm_cost_bytes(p.shape.pixels(), p.disparities), "sgm_aggregate cost volume");
  require_bytes(sum, sgm_sum_bytes(p.shape.pixels(), p.disparities), "sgm_aggregate sum volume");
  run_sgm_aggregate(cost, sum, p);
}

void Backend::sgm_select(const Buffer& sum, Buffer& left, Buffer* right, const SgmSelectParams& p) {
  require_frame("sgm_select");
  check_volume(p.shape, p.disparities, "sgm_select");
  require(p.uniqueness >= 0 && p.uniqueness <= 99,
          "sgm_select: uniqueness must be a percentage in [0, 99], got " + std::to_string(p.uniqueness));
  require_bytes(sum, sgm_sum_bytes(p.shape.pixels(), p.disparities), "sgm_select sum volume");
  require_bytes(left, disparity_bytes(p.shape.pixels()), "sgm_select left disparity");
  if (right != nullptr) {
    require_bytes(*right, disparity_bytes(p.shape.pixels()), "sgm_select right disparity");
    require(&left != right, "sgm_select: the left and right maps must be different buffers");
  }
  run_sgm_select(sum, left, right, p);
}

}  // namespace vkp
