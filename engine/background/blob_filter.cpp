#include "engine/background/blob_filter.h"

#include <vector>

#include "engine/kernels/background_kernels.h"
#include "engine/core/error.h"

namespace vkp {

int remove_small_blobs(std::span<uint8_t> mask, ImageShape shape, int min_area) {
  const int w = shape.width, h = shape.height;
  require(mask.size() >= shape.pixels(), "remove_small_blobs: mask smaller than the image");
  std::vector<uint8_t> seen(shape.pixels(), 0);
  std::vector<int> blob, stack;
  int kept = 0;
  for (size_t start = 0; start < shape.pixels(); ++start) {
    if (seen[start] || mask[start] != kLabelForeground) continue;
    // Flood fill one blob with an explicit stack (no recursion depth limit on big blobs).
    blob.clear();
    stack.assign(1, static_cast<int>(start));
    seen[start] = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      blob.push_back(i);
      const int x = i % w, y = i / w;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int n = ny * w + nx;
          if (!seen[n] && mask[n] == kLabelForeground) {
            seen[n] = 1;
            stack.push_back(n);
          }
        }
    }
    if (static_cast<int>(blob.size()) >= min_area) {
      ++kept;
    } else {
      for (int i : blob) mask[i] = 0;
    }
  }
  return kept;
}

}  // namespace vkp
