#include "kernels_cpu/block_match.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <vector>

namespace vkp::cpu {

namespace {

int clampi(int v, int lo, int hi) { return std::min(std::max(v, lo), hi); }

// One pixel's census code as one 64-bit word.
uint64_t code_at(std::span<const uint32_t> codes, size_t p) {
  return static_cast<uint64_t>(codes[2 * p]) | (static_cast<uint64_t>(codes[2 * p + 1]) << 32);
}

// Candidates of pixel x: the matching pixel must lie inside the other view.
int candidates(int x, const BlockMatchParams& p) {
  return std::min(p.max_disparity, p.right_view ? p.shape.width - x : x + 1);
}

void zero_padding(std::span<uint16_t> disparity, const ImageShape& s) {
  const size_t padded = disparity_bytes(s.pixels()) / sizeof(uint16_t);
  std::fill(disparity.begin() + static_cast<std::ptrdiff_t>(s.pixels()),
            disparity.begin() + static_cast<std::ptrdiff_t>(padded), uint16_t{0});
}

}  // namespace

namespace {

// The parabola's vertex offset in 1/16 px (pick_disparity in block_match.h).
int subpixel_offset(const uint16_t* cost, int n, int best, const BlockMatchParams& p) {
  if (!p.subpixel || best <= 0 || best >= n - 1) return 0;
  const int cm = cost[best - 1], c0 = cost[best], cp = cost[best + 1];
  const int a = cm - cp, q = 2 * (cm + cp - 2 * c0);
  if (q <= 0) return 0;
  const int magnitude = (32 * std::abs(a) + q) / (2 * q);
  return a < 0 ? -magnitude : magnitude;
}

uint16_t encode(int best, int offset) { return static_cast<uint16_t>(std::max(kDisparityScale * best + offset, 1)); }

}  // namespace

uint16_t pick_disparity(std::span<const uint16_t> cost, uint32_t texture, const BlockMatchParams& p) {
  const int n = static_cast<int>(cost.size());
  int best = 0;
  for (int d = 1; d < n; ++d)
    if (cost[d] < cost[best]) best = d;
  if (p.cost == MatchCost::Sad && texture < static_cast<uint32_t>(p.texture_threshold)) return 0;
  const uint32_t c0 = cost[best];
  if (p.uniqueness_percent > 0) {
    const uint32_t limit = c0 * static_cast<uint32_t>(100 + p.uniqueness_percent);
    for (int d = 0; d < n; ++d)
      if (std::abs(d - best) > 1 && static_cast<uint32_t>(cost[d]) * 100u <= limit) return 0;
  }
  return encode(best, subpixel_offset(cost.data(), n, best, p));
}

void block_match_reference(const MatchViews& v, std::span<const uint8_t> mask, const BlockMatchParams& p,
                           std::span<uint16_t> disparity) {
  const int w = p.shape.width, hgt = p.shape.height, h = p.block / 2, s = p.right_view ? -1 : 1;
  const bool sad = p.cost == MatchCost::Sad;
  auto ref_cost = [&](int xa, int ya, int xb, int yb) -> uint32_t {
    const size_t a = static_cast<size_t>(ya) * w + xa, b = static_cast<size_t>(yb) * w + xb;
    const bool left_ref = !p.right_view;
    if (sad) {
      const int va = left_ref ? v.left_gray[a] : v.right_gray[a];
      const int vb = left_ref ? v.right_gray[b] : v.left_gray[b];
      return static_cast<uint32_t>(std::abs(va - vb));
    }
    const uint64_t ca = left_ref ? code_at(v.left_codes, a) : code_at(v.right_codes, a);
    const uint64_t cb = left_ref ? code_at(v.right_codes, b) : code_at(v.left_codes, b);
    return static_cast<uint32_t>(std::popcount(ca ^ cb));
  };
  std::vector<uint16_t> cost(static_cast<size_t>(p.max_disparity));
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t pix = static_cast<size_t>(y) * w + x;
      if (!mask.empty() && mask[pix] == 0) {
        disparity[pix] = 0;
        continue;
      }
      const int n = candidates(x, p);
      uint32_t texture = 0;
      for (int d = 0; d < n; ++d) {
        uint32_t sum = 0;
        for (int j = -h; j <= h; ++j)
          for (int k = -h; k <= h; ++k) {
            const int yy = clampi(y + j, 0, hgt - 1), xa = clampi(x + k, 0, w - 1);
            sum += ref_cost(xa, yy, clampi(x + k - s * d, 0, w - 1), yy);
            if (sad && d == 0) {
              const uint8_t r = p.right_view ? v.right_gray[static_cast<size_t>(yy) * w + xa]
                                             : v.left_gray[static_cast<size_t>(yy) * w + xa];
              texture += static_cast<uint32_t>(std::abs(static_cast<int>(r) - p.prefilter_cap));
            }
          }
        cost[static_cast<size_t>(d)] = static_cast<uint16_t>(sum);
      }
      disparity[pix] = pick_disparity(std::span<const uint16_t>(cost).first(static_cast<size_t>(n)), texture, p);
    }
  zero_padding(disparity, p.shape);
}

namespace {

// The matcher's inner loops, each over the disparities of one column or pixel. They are inlined
// into match_rows, which is compiled twice (AVX2 and the baseline) and chosen at run time:
// integer results are the same either way.
#define VKP_SIMD_CLONES inline

// acc[d] += in[d] - out[d]: the window slides one column.
VKP_SIMD_CLONES void slide_costs(uint16_t* acc, const uint16_t* in, const uint16_t* out, int n) {
  for (int d = 0; d < n; ++d) acc[d] = static_cast<uint16_t>(acc[d] + in[d] - out[d]);
}
VKP_SIMD_CLONES void add_costs(uint16_t* acc, const uint16_t* col, int n) {
  for (int d = 0; d < n; ++d) acc[d] = static_cast<uint16_t>(acc[d] + col[d]);
}
// |a - b| as max - min keeps the arithmetic in bytes (one vector op per 32 candidates).
inline uint16_t pixel_cost(uint8_t a, uint8_t b) { return static_cast<uint8_t>(std::max(a, b) - std::min(a, b)); }
inline uint16_t pixel_cost(uint64_t a, uint64_t b) { return static_cast<uint16_t>(std::popcount(a ^ b)); }
// col[d] += c(a, o[d]).
template <class T>
VKP_SIMD_CLONES void add_pixel_costs(uint16_t* col, T a, const T* o, int n) {
  for (int d = 0; d < n; ++d) col[d] = static_cast<uint16_t>(col[d] + pixel_cost(a, o[d]));
}
// col[d] += c(a, o[d]) - c(b, q[d]): one row enters the column's window, one leaves.
template <class T>
VKP_SIMD_CLONES void slide_pixel_costs(uint16_t* col, T a, const T* o, T b, const T* q, int n) {
  for (int d = 0; d < n; ++d) col[d] = static_cast<uint16_t>(col[d] + pixel_cost(a, o[d]) - pixel_cost(b, q[d]));
}
// min over d of (cost[d] << 16 | d): the least cost and, among equal ones, the first d.
VKP_SIMD_CLONES uint32_t packed_min(const uint16_t* cost, int n) {
  uint32_t m = 0xffffffffu;
  for (int d = 0; d < n; ++d) m = std::min(m, (static_cast<uint32_t>(cost[d]) << 16) | static_cast<uint32_t>(d));
  return m;
}
VKP_SIMD_CLONES int count_at_most(const uint16_t* cost, int n, uint32_t limit) {
  int c = 0;
  for (int d = 0; d < n; ++d) c += static_cast<uint32_t>(cost[d]) <= limit ? 1 : 0;
  return c;
}

// pick_disparity with vector loops: cost * 100 <= c0 * (100 + u) is cost <= c0 * (100 + u) / 100
// in integers, so the uniqueness test counts costs under that limit, less best and its neighbours.
uint16_t pick_disparity_fast(const uint16_t* cost, int n, uint32_t texture, const BlockMatchParams& p) {
  if (p.cost == MatchCost::Sad && texture < static_cast<uint32_t>(p.texture_threshold)) return 0;
  const uint32_t packed = packed_min(cost, n);
  const int best = static_cast<int>(packed & 0xffffu);
  const uint32_t c0 = packed >> 16;
  if (p.uniqueness_percent > 0) {
    const uint32_t limit = c0 * static_cast<uint32_t>(100 + p.uniqueness_percent) / 100u;
    int others = count_at_most(cost, n, limit) - 1;
    if (best > 0 && cost[best - 1] <= limit) --others;
    if (best < n - 1 && cost[best + 1] <= limit) --others;
    if (others > 0) return 0;
  }
  return encode(best, subpixel_offset(cost, n, best, p));
}

// The fast matcher for the left view; block_match mirrors the images for the right view (which
// turns "x + d" into "x' - d" and leaves every window cost unchanged).
//
// Column sums V[c][d] = sum over the window's rows of c(ref(x), other(x - d)) for padded column
// c = x + h, kept per row and updated by one row in, one row out when the column was current
// for the row above (otherwise summed afresh: the top of a foreground blob). A pixel's cost is
// the running sum of 2h+1 columns. Loops run over d, contiguous, so the compiler vectorises them.
// Only columns that some masked pixel of the row needs are touched: the work follows the mask.
template <class T>
class RowMatcher {
 public:
  RowMatcher(const std::vector<std::vector<T>>& ref_rows, const std::vector<std::vector<T>>& other_rev,
             const std::vector<std::vector<uint8_t>>& texture_rows, const BlockMatchParams& p)
      : ref_(ref_rows), other_(other_rev), tex_rows_(texture_rows), p_(p), w_(p.shape.width),
        h_(p.block / 2), nd_(p.max_disparity), cols_(static_cast<size_t>(w_ + 2 * h_)),
        v_(cols_ * nd_), tex_(cols_), stamp_(cols_, -2), sum_(nd_) {}

  // Disparities of row y at pixels [xa, xb).
  void match_span(int y, int xa, int xb, uint16_t* out) {
    for (int c = xa; c < xb + 2 * h_; ++c) refresh_column(c, y);
    std::fill(sum_.begin(), sum_.end(), uint16_t{0});
    uint32_t texture = 0;
    for (int c = xa; c < xa + 2 * h_; ++c) {
      add(sum_.data(), column(c));
      texture += tex_[c];
    }
    for (int x = xa; x < xb; ++x) {
      // sum_ holds columns [x, x + 2h) here; it gains x + 2h for pixel x and then loses x.
      if (x == xa) {
        add(sum_.data(), column(x + 2 * h_));
      } else {
        slide_costs(sum_.data(), column(x + 2 * h_), column(x - 1), nd_);
        texture -= tex_[x - 1];
      }
      texture += tex_[x + 2 * h_];
      out[x] = pick_disparity_fast(sum_.data(), std::min(nd_, x + 1), texture, p_);
    }
  }

 private:
  uint16_t* column(int c) { return v_.data() + static_cast<size_t>(c) * nd_; }
  void add(uint16_t* acc, const uint16_t* col) const { add_costs(acc, col, nd_); }
  int row(int y) const { return clampi(y, 0, p_.shape.height - 1); }

  // other_[r][i] = other(clamp(w + h - 1 - i)), so other(x - d) = other_[r][w + 2h - 1 - c + d].
  const T* other_from(int r, int c) const { return other_[r].data() + (w_ + 2 * h_ - 1 - c); }

  void refresh_column(int c, int y) {
    if (stamp_[c] == y) return;
    uint16_t* col = column(c);
    if (stamp_[c] == y - 1) {
      const int in = row(y + h_), out = row(y - h_ - 1);
      slide_pixel_costs(col, ref_[in][c], other_from(in, c), ref_[out][c], other_from(out, c), nd_);
      if (!tex_rows_.empty()) tex_[c] += tex_rows_[in][c] - tex_rows_[out][c];
    } else {
      std::fill(col, col + nd_, uint16_t{0});
      tex_[c] = 0;
      for (int j = -h_; j <= h_; ++j) {
        const int r = row(y + j);
        add_pixel_costs(col, ref_[r][c], other_from(r, c), nd_);
        if (!tex_rows_.empty()) tex_[c] += tex_rows_[r][c];
      }
    }
    stamp_[c] = y;
  }

  const std::vector<std::vector<T>>& ref_;
  const std::vector<std::vector<T>>& other_;
  const std::vector<std::vector<uint8_t>>& tex_rows_;
  const BlockMatchParams& p_;
  int w_, h_, nd_;
  size_t cols_;
  std::vector<uint16_t> v_;
  std::vector<int32_t> tex_;
  std::vector<int> stamp_;
  std::vector<uint16_t> sum_;
};

// Row r of an image, padded by h clamped pixels either side: padded[c] = img(clamp(c - h), r).
// row(r) gives the image row (already mirrored for the right view).
template <class T, class Row>
std::vector<std::vector<T>> padded_rows(const ImageShape& s, int h, Row row) {
  const int w = s.width;
  std::vector<std::vector<T>> rows(static_cast<size_t>(s.height), std::vector<T>(static_cast<size_t>(w + 2 * h)));
  for (int r = 0; r < s.height; ++r) {
    const std::vector<T> src = row(r);
    T* dst = rows[r].data();
    std::fill(dst, dst + h, src[0]);
    std::copy(src.begin(), src.end(), dst + h);
    std::fill(dst + h + w, dst + w + 2 * h, src[w - 1]);
  }
  return rows;
}

// Row r reversed and padded for the other view: rev[i] = img(clamp(w + h - 1 - i), r), long
// enough for every x - d the matcher reads (x >= -h, d < max_disparity).
template <class T, class Row>
std::vector<std::vector<T>> reversed_rows(const ImageShape& s, int h, int nd, Row row) {
  const int w = s.width, len = w + 2 * h + nd;
  std::vector<std::vector<T>> rows(static_cast<size_t>(s.height), std::vector<T>(static_cast<size_t>(len)));
  for (int r = 0; r < s.height; ++r) {
    const std::vector<T> src = row(r);
    T* dst = rows[r].data();
    std::fill(dst, dst + h, src[w - 1]);                // i < h: x = w + h - 1 - i >= w
    std::reverse_copy(src.begin(), src.end(), dst + h);  // i = h .. h + w - 1: x = w - 1 .. 0
    std::fill(dst + h + w, dst + len, src[0]);           // x < 0
  }
  return rows;
}

// Matches rows [y0, y1) of the left view, following the mask's foreground spans.
template <class T>
void match_rows(const std::vector<std::vector<T>>& ref, const std::vector<std::vector<T>>& other,
                const std::vector<std::vector<uint8_t>>& tex, std::span<const uint8_t> mask, const BlockMatchParams& p,
                int y0, int y1, std::span<uint16_t> out) {
  RowMatcher<T> m(ref, other, tex, p);
  const int w = p.shape.width;
  for (int y = y0; y < y1; ++y) {
    uint16_t* row_out = out.data() + static_cast<size_t>(y) * w;
    if (mask.empty()) {
      m.match_span(y, 0, w, row_out);
      continue;
    }
    const uint8_t* mrow = mask.data() + static_cast<size_t>(y) * w;
    for (int x = 0; x < w;) {
      if (mrow[x] == 0) {
        row_out[x++] = 0;
        continue;
      }
      int xe = x;
      while (xe < w && mrow[xe] != 0) ++xe;
      m.match_span(y, x, xe, row_out);
      x = xe;
    }
  }
}

// match_rows with every loop inlined, for AVX2 and for the baseline instruction set.
template <class T>
[[gnu::target("avx2"), gnu::flatten]] void match_rows_avx2(const std::vector<std::vector<T>>& ref,
                                                            const std::vector<std::vector<T>>& other,
                                                            const std::vector<std::vector<uint8_t>>& tex,
                                                            std::span<const uint8_t> mask, const BlockMatchParams& p,
                                                            int y0, int y1, std::span<uint16_t> out) {
  match_rows(ref, other, tex, mask, p, y0, y1, out);
}
template <class T>
[[gnu::flatten]] void match_rows_baseline(const std::vector<std::vector<T>>& ref,
                                          const std::vector<std::vector<T>>& other,
                                          const std::vector<std::vector<uint8_t>>& tex, std::span<const uint8_t> mask,
                                          const BlockMatchParams& p, int y0, int y1, std::span<uint16_t> out) {
  match_rows(ref, other, tex, mask, p, y0, y1, out);
}
template <class T>
void match_rows_fastest(const std::vector<std::vector<T>>& ref, const std::vector<std::vector<T>>& other,
                        const std::vector<std::vector<uint8_t>>& tex, std::span<const uint8_t> mask,
                        const BlockMatchParams& p, int y0, int y1, std::span<uint16_t> out) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2)
    match_rows_avx2(ref, other, tex, mask, p, y0, y1, out);
  else
    match_rows_baseline(ref, other, tex, mask, p, y0, y1, out);
}

// Bands of rows over the pool, at least 16 rows each: a band's first row sums its columns
// afresh (2h+1 rows of work), so a band should be several windows tall. The integer costs are
// the same however the rows are banded.
template <class T>
void match_left(const std::vector<std::vector<T>>& ref, const std::vector<std::vector<T>>& other,
                const std::vector<std::vector<uint8_t>>& tex, std::span<const uint8_t> mask, const BlockMatchParams& p,
                std::span<uint16_t> out, ThreadPool* pool) {
  const size_t grain = std::max<size_t>(16, static_cast<size_t>(p.block));
  parallel_for(pool, static_cast<size_t>(p.shape.height), grain, [&](size_t y0, size_t y1) {
    match_rows_fastest(ref, other, tex, mask, p, static_cast<int>(y0), static_cast<int>(y1), out);
  });
}

// A pixel's index after mirroring the row (right view -> left-view problem).
size_t mirrored(const ImageShape& s, int x, int y, bool mirror) {
  return static_cast<size_t>(y) * s.width + (mirror ? s.width - 1 - x : x);
}

}  // namespace

void block_match(const MatchViews& v, std::span<const uint8_t> mask, const BlockMatchParams& p,
                 std::span<uint16_t> disparity, ThreadPool* pool) {
  const ImageShape& s = p.shape;
  const int h = p.block / 2;
  const bool mirror = p.right_view;
  const size_t w = static_cast<size_t>(s.width);
  // Row r of a per-pixel array, mirrored for the right view, converted by `get`.
  auto row_of = [&](auto get) {
    return [&, get](int r) {
      using T = decltype(get(size_t{0}));
      std::vector<T> out(w);
      const size_t base = r * w;
      if (mirror) {
        for (size_t x = 0; x < w; ++x) out[x] = get(base + w - 1 - x);
      } else {
        for (size_t x = 0; x < w; ++x) out[x] = get(base + x);
      }
      return out;
    };
  };
  std::vector<uint8_t> mask_m;
  if (!mask.empty() && mirror) {
    mask_m.resize(s.pixels());
    for (int y = 0; y < s.height; ++y)
      for (size_t x = 0; x < w; ++x) mask_m[y * w + x] = mask[mirrored(s, static_cast<int>(x), y, mirror)];
  }
  const std::span<const uint8_t> mask_view = mirror ? std::span<const uint8_t>(mask_m) : mask;
  std::vector<uint16_t> out(s.pixels());
  if (p.cost == MatchCost::Sad) {
    const auto ref_img = mirror ? v.right_gray : v.left_gray;
    const auto oth_img = mirror ? v.left_gray : v.right_gray;
    const auto ref = padded_rows<uint8_t>(s, h, row_of([&](size_t i) { return ref_img[i]; }));
    const auto oth = reversed_rows<uint8_t>(s, h, p.max_disparity, row_of([&](size_t i) { return oth_img[i]; }));
    std::vector<std::vector<uint8_t>> tex;
    if (p.texture_threshold > 0) {
      const int cap = p.prefilter_cap;
      tex = padded_rows<uint8_t>(
          s, h, row_of([&](size_t i) { return static_cast<uint8_t>(std::abs(ref_img[i] - cap)); }));
    }
    match_left(ref, oth, tex, mask_view, p, out, pool);
  } else {
    const auto ref_codes = mirror ? v.right_codes : v.left_codes;
    const auto oth_codes = mirror ? v.left_codes : v.right_codes;
    const auto ref = padded_rows<uint64_t>(s, h, row_of([&](size_t i) { return code_at(ref_codes, i); }));
    const auto oth =
        reversed_rows<uint64_t>(s, h, p.max_disparity, row_of([&](size_t i) { return code_at(oth_codes, i); }));
    match_left(ref, oth, {}, mask_view, p, out, pool);
  }
  if (mirror) {
    for (int y = 0; y < s.height; ++y)
      for (size_t x = 0; x < w; ++x) disparity[mirrored(s, static_cast<int>(x), y, mirror)] = out[y * w + x];
  } else {
    std::copy(out.begin(), out.end(), disparity.begin());
  }
  zero_padding(disparity, s);
}

}  // namespace vkp::cpu
