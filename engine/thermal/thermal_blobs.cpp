#include "engine/thermal/thermal_blobs.h"

#include <algorithm>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace vkp::thermal {

namespace {

// A piece of a labelled blob: its label and the columns it keeps.
struct Piece {
  int label = 0, x0 = 0, x1 = 0;
  bool split = false;
};

// The upper half's warm pixels per column of the blob's box: heads and shoulders stand apart
// where legs and arms of neighbours cross.
std::vector<int> upper_profile(const cv::Mat& labels, int label, const cv::Rect& box) {
  std::vector<int> profile(static_cast<size_t>(box.width), 0);
  for (int y = box.y; y < box.y + (box.height + 1) / 2; ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = box.x; x < box.x + box.width; ++x)
      if (row[x] == label) ++profile[static_cast<size_t>(x - box.x)];
  }
  return profile;
}

std::vector<int> smoothed(std::span<const int> p, int radius) {
  std::vector<int> out(p.size(), 0);
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    int sum = 0, n = 0;
    for (int k = std::max(0, i - radius); k <= std::min(static_cast<int>(p.size()) - 1, i + radius); ++k, ++n) sum += p[k];
    out[static_cast<size_t>(i)] = sum / std::max(1, n);
  }
  return out;
}

WarmBlob measure(const cv::Mat& labels, const std::vector<float>& response, int width, const Piece& p,
                 const cv::Rect& box) {
  int x0 = p.x1, x1 = p.x0 - 1, y0 = box.y + box.height, y1 = box.y - 1, n = 0;
  double sum = 0;
  for (int y = box.y; y < box.y + box.height; ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = p.x0; x < p.x1; ++x) {
      if (row[x] != p.label) continue;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      sum += response[static_cast<size_t>(y) * width + x];
      ++n;
    }
  }
  WarmBlob b;
  b.pixels = n;
  b.split = p.split;
  if (n == 0) return b;
  b.box = {static_cast<double>(x0), static_cast<double>(y0), static_cast<double>(x1 - x0 + 1),
           static_cast<double>(y1 - y0 + 1)};
  b.score = sum / n / 255.0;
  return b;
}

// Pixels at least r.grow that are connected to one at least r.threshold: a body's dimmer clothes
// stay with its warm face and hands, and dim things that touch nothing warm are dropped.
cv::Mat hysteresis_mask(std::span<const float> response, const ImageShape& shape, const BlobRules& r) {
  cv::Mat low(shape.height, shape.width, CV_8UC1);
  for (int y = 0; y < shape.height; ++y) {
    uint8_t* row = low.ptr<uint8_t>(y);
    for (int x = 0; x < shape.width; ++x) row[x] = response[static_cast<size_t>(y) * shape.width + x] >= r.grow ? 255 : 0;
  }
  cv::Mat labels;
  const int count = cv::connectedComponents(low, labels, 8, CV_32S);
  std::vector<uint8_t> warm(static_cast<size_t>(count), 0);
  for (int y = 0; y < shape.height; ++y) {
    const int* row = labels.ptr<int>(y);
    for (int x = 0; x < shape.width; ++x)
      if (response[static_cast<size_t>(y) * shape.width + x] >= r.threshold) warm[row[x]] = 1;
  }
  warm[0] = 0;
  for (int y = 0; y < shape.height; ++y) {
    const int* row = labels.ptr<int>(y);
    uint8_t* out = low.ptr<uint8_t>(y);
    for (int x = 0; x < shape.width; ++x) out[x] = warm[row[x]] ? 255 : 0;
  }
  return low;
}

}  // namespace

std::vector<std::pair<int, int>> profile_cuts(std::span<const int> profile, double valley) {
  const int n = static_cast<int>(profile.size());
  std::vector<int> right_max(static_cast<size_t>(n) + 1, 0);  // the highest column at or after i
  for (int i = n - 1; i >= 0; --i) right_max[i] = std::max(right_max[i + 1], profile[i]);
  const auto low = [&](int i, int left_max) { return profile[i] < valley * std::min(left_max, right_max[i]); };
  std::vector<std::pair<int, int>> ranges;
  int begin = 0, left_max = n > 0 ? profile[0] : 0;
  for (int i = 1; i < n; ++i) {
    if (!low(i, left_max)) {
      left_max = std::max(left_max, profile[i]);
      continue;
    }
    // The valley is the run of low columns; cut at its deepest.
    int deepest = i;
    for (; i < n && low(i, left_max); ++i)
      if (profile[i] < profile[deepest]) deepest = i;
    ranges.push_back({begin, deepest});
    begin = deepest;
    left_max = *std::max_element(profile.begin() + deepest, profile.begin() + std::min(i + 1, n));
  }
  ranges.push_back({begin, n});
  return ranges;
}

bool shaped_like_a_person(const WarmBlob& b, const ImageShape& shape, const BlobRules& r) {
  if (b.pixels == 0 || b.box.h < r.min_height * shape.height) return false;
  const double aspect = b.box.h / b.box.w, fill = b.pixels / (b.box.w * b.box.h);
  return aspect >= r.min_aspect && aspect <= r.max_aspect && fill >= r.min_fill && fill <= r.max_fill;
}

std::vector<WarmBlob> warm_people(std::span<const float> response, const ImageShape& shape, const BlobRules& r) {
  std::vector<WarmBlob> people;
  for (const WarmBlob& b : warm_candidates(response, shape, r))
    if (shaped_like_a_person(b, shape, r)) people.push_back(b);
  return people;
}

std::vector<WarmBlob> warm_candidates(std::span<const float> response, const ImageShape& shape, const BlobRules& r) {
  cv::Mat mask = hysteresis_mask(response, shape, r);
  if (r.close_px > 0) {
    // Taller than wide: it joins the pieces of one upright body (legs cut off by a cold belt)
    // more than it joins neighbours standing side by side.
    const cv::Size k(2 * ((r.close_px + 2) / 3) + 1, 2 * r.close_px + 1);
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, k));
  }
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  const std::vector<float> copy(response.begin(), response.end());
  std::vector<WarmBlob> people;
  for (int l = 1; l < count; ++l) {
    const cv::Rect box(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP),
                       stats.at<int>(l, cv::CC_STAT_WIDTH), stats.at<int>(l, cv::CC_STAT_HEIGHT));
    if (box.height < r.min_height * shape.height) continue;
    std::vector<Piece> pieces = {{l, box.x, box.x + box.width, false}};
    if (box.width > r.max_width_ratio * box.height) {
      const std::vector<int> profile = smoothed(upper_profile(labels, l, box), std::max(1, box.height / 40));
      const auto cuts = profile_cuts(profile, r.split_valley);
      if (cuts.size() > 1) {
        pieces.clear();
        for (const auto& [a, b] : cuts) pieces.push_back({l, box.x + a, box.x + b, true});
      }
    }
    for (const Piece& p : pieces)
      if (const WarmBlob b = measure(labels, copy, shape.width, p, box); b.pixels > 0) people.push_back(b);
  }
  return people;
}

}  // namespace vkp::thermal
