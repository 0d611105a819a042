#include "kernels_cpu/census_transform.h"

#include <algorithm>
#include <vector>

#include "engine/core/error.h"

namespace vkp::cpu {

namespace {

constexpr int kRows = 2 * kCensusRadiusY + 1;

// The window's rows around image row y, clamped to the image, each widened by kCensusRadiusX
// copies of its edge pixel either side: clamped columns without a branch per pixel.
void padded_rows(std::span<const uint8_t> image, const ImageShape& s, int y, std::vector<uint8_t>& rows) {
  const int stride = s.width + 2 * kCensusRadiusX;
  rows.resize(static_cast<size_t>(kRows) * stride);
  for (int r = 0; r < kRows; ++r) {
    const uint8_t* src = image.data() + static_cast<size_t>(std::clamp(y + r - kCensusRadiusY, 0, s.height - 1)) * s.width;
    uint8_t* dst = rows.data() + static_cast<size_t>(r) * stride;
    std::fill(dst, dst + kCensusRadiusX, src[0]);
    std::copy(src, src + s.width, dst + kCensusRadiusX);
    std::fill(dst + kCensusRadiusX + s.width, dst + stride, src[s.width - 1]);
  }
}

// One comparison for a whole row at a time (bit `bit` of word `word`), so the loop over x
// vectorises.
void compare_row(const uint8_t* neighbour, const uint8_t* centre, int width, int bit, uint32_t* word) {
  for (int x = 0; x < width; ++x) word[x] |= static_cast<uint32_t>(neighbour[x] < centre[x]) << bit;
}

}  // namespace

void census_transform(std::span<const uint8_t> image, const ImageShape& shape, std::span<uint32_t> codes, ThreadPool* pool) {
  require(image.size() >= shape.pixels(), "census_transform: image smaller than its shape");
  require(codes.size() >= shape.pixels() * kCensusWords, "census_transform: codes buffer too small");
  const int W = shape.width, stride = W + 2 * kCensusRadiusX;
  parallel_for(pool, static_cast<size_t>(shape.height), rows_grain(W), [&](size_t y0, size_t y1) {
    std::vector<uint8_t> rows;
    std::vector<uint32_t> low(W), high(W);
    for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
      padded_rows(image, shape, y, rows);
      const uint8_t* centre = rows.data() + kCensusRadiusY * stride + kCensusRadiusX;
      std::fill(low.begin(), low.end(), 0u);
      std::fill(high.begin(), high.end(), 0u);
      int bit = 0;  // k of the header: row-major over the window, centre skipped
      for (int r = 0; r < kRows; ++r) {
        for (int dx = -kCensusRadiusX; dx <= kCensusRadiusX; ++dx, ++bit) {
          if (r == kCensusRadiusY && dx == 0) {
            --bit;
            continue;
          }
          const uint8_t* neighbour = rows.data() + static_cast<size_t>(r) * stride + kCensusRadiusX + dx;
          if (bit < 32)
            compare_row(neighbour, centre, W, bit, low.data());
          else
            compare_row(neighbour, centre, W, bit - 32, high.data());
        }
      }
      uint32_t* out = codes.data() + static_cast<size_t>(y) * W * kCensusWords;
      for (int x = 0; x < W; ++x) {
        out[2 * x] = low[x];
        out[2 * x + 1] = high[x];
      }
    }
  });
}

}  // namespace vkp::cpu
