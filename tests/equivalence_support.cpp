#include "equivalence_support.h"

#include <algorithm>
#include <limits>

#include "engine/kernels/background_kernels.h"
#include "engine/rdsf/rdsf_rectangles.h"
#include "kernels_cpu/depth_quantize.h"

namespace vkp::test {

DepthFrame random_depth_frame(int width, int height, uint64_t seed, const DepthBinning& binning) {
  DepthFrame f;
  f.width = width;
  f.height = height;
  f.source = "random";
  f.depth_m.resize(static_cast<size_t>(width) * height);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> depth(-1.0f, 9.0f);
  std::uniform_int_distribution<int> pick(0, 99);
  const std::vector<float> edges = binning.edges();
  std::uniform_int_distribution<size_t> edge(0, edges.size() - 1);
  for (float& z : f.depth_m) {
    const int p = pick(rng);
    if (p < 5) z = std::numeric_limits<float>::quiet_NaN();
    else if (p < 8) z = 0.0f;
    else if (p < 9) z = (p % 2 ? 1.0f : -1.0f) * std::numeric_limits<float>::infinity();
    else if (p < 10) z = std::numeric_limits<float>::denorm_min() * 7.0f;
    else if (p < 15) z = edges[edge(rng)];                                    // exactly on an edge
    else if (p < 20) z = std::nextafter(edges[edge(rng)], -1.0f);             // just below one
    else z = depth(rng);
  }
  return f;
}

std::vector<uint8_t> reference_depth_bins(const DepthFrame& frame, const DepthBinning& binning) {
  const std::vector<float> edges = binning.edges();
  std::vector<uint8_t> bins(depth_bins_bytes(frame.depth_m.size()), DepthBinning::kNoBin);
  for (size_t i = 0; i < frame.depth_m.size(); ++i) bins[i] = cpu::depth_bin_reference(frame.depth_m[i], edges);
  return bins;
}

rdsf::Model random_rdsf_model(int weak, uint64_t seed, float lo, float hi, bool cascade) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> rect(0, rdsf::kRectangles - 1);
  std::uniform_real_distribution<float> value(lo, hi);
  rdsf::Model m;
  for (int t = 0; t < weak; ++t) {
    rdsf::WeakClassifier w;
    w.rect_a = static_cast<uint16_t>(rect(rng));
    do w.rect_b = static_cast<uint16_t>(rect(rng));
    while (w.rect_b == w.rect_a);
    w.lut.resize(m.lut_bins);
    for (float& v : w.lut) v = value(rng);
    if (cascade && t % 7 == 6) w.reject_below = -0.2f * static_cast<float>(t) / 7.0f - 0.5f;
    m.weak.push_back(std::move(w));
  }
  return m;
}

std::vector<uint8_t> random_label_mask(int w, int h, double density, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<uint8_t> m(gray_bytes(static_cast<size_t>(w) * h), 0);
  std::vector<double> block((w / 5 + 1) * (h / 5 + 1));
  for (auto& b : block) b = u(rng);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool on = (block[(y / 5) * (w / 5 + 1) + x / 5] < density) != (u(rng) < 0.05);
      m[static_cast<size_t>(y) * w + x] = on ? kLabelForeground : (u(rng) < 0.2 ? kLabelShadow : 0);
    }
  return m;
}

StereoPair random_stepped_pair(int w, int h, uint64_t seed, int max_shift) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> level(0, 255), noise(-3, 3), coin(0, 40);
  StereoPair p{{{w, h}, std::vector<uint8_t>(static_cast<size_t>(w) * h)}, {{w, h}, {}}};
  for (auto& v : p.left.pixels) v = static_cast<uint8_t>(coin(rng) == 0 ? 255 * (level(rng) & 1) : level(rng) / 4 * 4);
  // Flat patch: ties everywhere in it.
  for (int y = 0; y < h / 3; ++y)
    for (int x = 0; x < w / 4; ++x) p.left.pixels[static_cast<size_t>(y) * w + x] = 90;
  p.right.pixels.resize(p.left.pixels.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int d = max_shift * (x * 3 / std::max(w, 1)) / 3;
      const int xs = std::min(x + d, w - 1);
      p.right.pixels[static_cast<size_t>(y) * w + x] =
          static_cast<uint8_t>(std::clamp(p.left.pixels[static_cast<size_t>(y) * w + xs] + noise(rng), 0, 255));
    }
  return p;
}

GuardedBuffer::GuardedBuffer(Backend& backend, size_t bytes)
    : backend_(backend), bytes_(bytes), buffer_(backend.create_buffer(bytes + kGuardBytes)) {
  std::vector<uint32_t> guard(kGuardBytes / 4, kSentinel);
  backend_.upload(*buffer_, guard.data(), kGuardBytes, bytes_);
}

void GuardedBuffer::fill_payload(uint32_t word) {
  std::vector<uint32_t> fill((bytes_ + 3) / 4, word);
  backend_.upload(*buffer_, fill.data(), bytes_, 0);
}

bool GuardedBuffer::guard_intact() const {
  std::vector<uint32_t> guard(kGuardBytes / 4);
  backend_.download(*buffer_, guard.data(), kGuardBytes, bytes_);
  for (uint32_t w : guard)
    if (w != kSentinel) return false;
  return true;
}

}  // namespace vkp::test
