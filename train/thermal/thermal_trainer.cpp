#include "train/thermal/thermal_trainer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/error.h"
#include "engine/thermal/thermal_blobs.h"
#include "engine/thermal/thermal_detector.h"
#include "kernels_cpu/thermal_filter.h"

namespace vkp::thermal {

namespace {

using nlohmann::json;
constexpr int kBins = 256;
constexpr int kMinPersonPixels = 150;
// A filter is placed only where at least this share of person pixels is not yet covered.
constexpr double kMinUncovered = 0.03;

// Values binned over [lo, hi] of every image's pixels.
struct ValueBins {
  double lo = 0, width = 1;
  std::vector<double> person = std::vector<double>(kBins, 0), other = std::vector<double>(kBins, 0);
  int bin(double v) const { return std::clamp(static_cast<int>((v - lo) / width), 0, kBins - 1); }
  double centre(int b) const { return lo + (b + 0.5) * width; }
  double share(int b) const { return person[b] + other[b] > 0 ? person[b] / (person[b] + other[b]) : 0; }
};

ValueBins bin_values(const std::vector<LabelledImage>& images) {
  std::vector<uint16_t> all;
  for (const LabelledImage& im : images)
    for (size_t i = 0; i < im.image.values.size(); i += 7) all.push_back(im.image.values[i]);
  require(!all.empty(), "train thermal: no pixels to learn from");
  std::sort(all.begin(), all.end());
  ValueBins b;
  b.lo = all[all.size() / 1000];
  const double hi = all[all.size() - 1 - all.size() / 1000];
  b.width = std::max(1.0, (hi - b.lo) / kBins);
  for (const LabelledImage& im : images)
    for (size_t i = 0; i < im.image.values.size(); ++i)
      (im.person[i] ? b.person : b.other)[b.bin(im.image.values[i])] += 1;
  return b;
}

}  // namespace

std::vector<LabelledImage> dataset_images(const SimDataset& d, int frame_step) {
  require(std::find(d.sensors.begin(), d.sensors.end(), "thermal") != d.sensors.end(),
          d.dir + ": a dataset without a thermal camera (scenario " + d.scenario + ")");
  std::vector<LabelledImage> out;
  for (size_t f = 0; f < d.frames.size(); f += static_cast<size_t>(frame_step)) {
    LabelledImage im;
    im.image = read_thermal_image(d.frames[f].path("thermal"), kSimulatorKelvinPerUnit);
    const std::string labels_path = d.frames[f].path("thermal_labels");
    const cv::Mat labels = cv::imread(labels_path, cv::IMREAD_UNCHANGED);
    require_io(labels.type() == CV_16UC1 && labels.cols == im.image.shape.width && labels.rows == im.image.shape.height,
               labels_path + ": thermal labels must be 16-bit and the thermal image's size");
    im.person.assign(im.image.values.size(), 0);
    std::map<int, std::array<int, 5>> people;  // id -> x0, y0, x1, y1, pixels
    for (int y = 0; y < labels.rows; ++y)
      for (int x = 0; x < labels.cols; ++x) {
        const int id = labels.at<uint16_t>(y, x);
        if (id == 0) continue;
        im.person[static_cast<size_t>(y) * labels.cols + x] = 1;
        auto [it, fresh] = people.try_emplace(id, std::array<int, 5>{x, y, x, y, 0});
        auto& b = it->second;
        b = {std::min(b[0], x), std::min(b[1], y), std::max(b[2], x), std::max(b[3], y), b[4] + 1};
      }
    im.truth.file = d.frames[f].path("thermal");
    im.truth.width = labels.cols, im.truth.height = labels.rows;
    for (const auto& [id, b] : people) {
      const ImageBox box{static_cast<double>(b[0]), static_cast<double>(b[1]), static_cast<double>(b[2] - b[0] + 1),
                         static_cast<double>(b[3] - b[1] + 1)};
      if (b[4] >= kMinPersonPixels) {
        im.truth.people.push_back(box);
        im.truth.match.push_back(box);
      } else {
        im.truth.ignore.push_back(box);
      }
    }
    out.push_back(std::move(im));
  }
  return out;
}

std::vector<LabelledImage> annotated_images(const std::string& truth_path, const std::vector<ThermalTruthImage>& truth) {
  const std::filesystem::path root = std::filesystem::path(truth_path).parent_path();
  std::vector<LabelledImage> out;
  for (const ThermalTruthImage& t : truth) {
    LabelledImage im;
    im.image = read_thermal_image((root / t.file).string());
    im.truth = t;
    const ImageShape& s = im.image.shape;
    im.person.assign(im.image.values.size(), 0);
    for (const ImageBox& b : t.people)
      for (int y = std::max(0, static_cast<int>(b.v)); y < std::min(s.height, static_cast<int>(b.v + b.h)); ++y)
        for (int x = std::max(0, static_cast<int>(b.u)); x < std::min(s.width, static_cast<int>(b.u + b.w)); ++x)
          im.person[static_cast<size_t>(y) * s.width + x] = 1;
    out.push_back(std::move(im));
  }
  return out;
}

std::vector<ThermalFilter> learn_bank(const std::vector<LabelledImage>& images, int filters, json* report) {
  const ValueBins bins = bin_values(images);
  const double per_unit = images.front().image.radiometric() ? images.front().image.kelvin_per_unit : 1.0;
  // The share of person pixels at each value (over bins that hold pixels), 0..1, smoothed over 5 bins.
  std::vector<double> share(kBins, 0), covered(kBins, 0);
  for (int b = 0; b < kBins; ++b) {
    double p = 0, all = 0;
    for (int k = std::max(0, b - 2); k <= std::min(kBins - 1, b + 2); ++k) p += bins.person[k], all += bins.person[k] + bins.other[k];
    share[b] = all > 0 ? p / all : 0;
  }
  std::vector<ThermalFilter> bank;
  json placed = json::array();
  for (int k = 0; k < filters; ++k) {
    // The next filter goes where the share is least covered by those placed so far.
    int top = 0;
    for (int b = 1; b < kBins; ++b)
      if (share[b] - covered[b] > share[top] - covered[top]) top = b;
    const double peak = share[top] - covered[top];
    if (peak < kMinUncovered) break;
    // It reaches as far as the uncovered share stays above half its peak, on each side.
    int lo = top, hi = top;
    while (lo > 0 && share[lo - 1] - covered[lo - 1] >= peak / 2) --lo;
    while (hi < kBins - 1 && share[hi + 1] - covered[hi + 1] >= peak / 2) ++hi;
    // At the run's share-weighted centre (its peak where the share is highest), reaching both
    // ends of the run: past the shorter end by no more than the longer side's length.
    double sum = 0, weight = 0;
    for (int b = lo; b <= hi; ++b) sum += (share[b] - covered[b]) * bins.centre(b), weight += share[b] - covered[b];
    const double mean = sum / weight;
    const double spread = std::max(mean - bins.centre(lo), bins.centre(hi) - mean) + bins.width;
    const double edge = std::min(share[lo], share[hi]);
    ThermalFilter f{static_cast<float>(mean), static_cast<float>(spread), static_cast<float>(255 * std::min(edge, share[top])),
                    static_cast<float>(255 * share[top])};
    for (int b = 0; b < kBins; ++b) covered[b] = std::max(covered[b], cpu::thermal_filter_value(f, static_cast<float>(bins.centre(b))) / 255.0);
    placed.push_back({{"mean", mean * per_unit}, {"spread", spread * per_unit}, {"top", f.high}, {"lift", f.low}});
    f.mean = static_cast<float>(mean * per_unit), f.spread = static_cast<float>(spread * per_unit);
    bank.push_back(f);
  }
  require(!bank.empty(), "train thermal: no value is more often a person's than not (no filter to place)");
  if (report != nullptr) (*report)["bank"] = placed;
  return bank;
}

BlobRules choose_rules(Backend& backend, const std::vector<LabelledImage>& images,
                       const std::vector<ThermalFilter>& bank, json* report) {
  Part part{bank, {}};
  std::vector<Filtered> filtered;
  std::vector<double> heights;
  for (const LabelledImage& im : images) {
    filtered.push_back(filter_image(backend, im.image, bank_in_units(part, im.image)));
    for (const ImageBox& b : im.truth.people) heights.push_back(b.h / im.image.shape.height);
  }
  require(!heights.empty(), "train thermal: the images show no people to choose the rules on");
  std::sort(heights.begin(), heights.end());
  BlobRules best;
  best.min_height = 0.6 * heights[heights.size() / 20];
  double best_f1 = -1;
  BoxScore best_score;
  // The mask rules make the candidates (the costly part, once per setting); the shape rules only
  // filter them.
  for (double t : {0.4, 0.55, 0.7})
    for (double g : {0.1, 0.2, 0.3, 1.0})
      for (int close : {1, 3, 6})
        for (double valley : {0.3, 0.5, 0.7}) {
          BlobRules mask = best;
          mask.threshold = t * 255, mask.grow = std::min(g, t) * 255, mask.close_px = close, mask.split_valley = valley;
          std::vector<std::vector<WarmBlob>> candidates;
          for (size_t i = 0; i < images.size(); ++i)
            candidates.push_back(warm_candidates(filtered[i].response, images[i].image.shape, mask));
          for (double aspect : {0.8, 1.2})
            for (double fill : {0.2, 0.35})
              for (double full : {0.75, 1.0}) {
                BlobRules r = mask;
                r.min_aspect = aspect, r.min_fill = fill, r.max_fill = full;
                BoxScore s;
                for (size_t i = 0; i < images.size(); ++i) {
                  std::vector<ImageBox> boxes;
                  for (const WarmBlob& c : candidates[i])
                    if (shaped_like_a_person(c, images[i].image.shape, r)) boxes.push_back(c.box);
                  s += score_boxes(boxes, images[i].truth, 0.3);
                }
                if (s.f1() > best_f1) best_f1 = s.f1(), best = r, best_score = s;
              }
        }
  if (report != nullptr)
    (*report)["training_score"] = {{"f1", best_f1},
                                   {"precision", best_score.precision()},
                                   {"recall", best_score.recall()},
                                   {"true_positives", best_score.true_positives},
                                   {"false_positives", best_score.false_positives},
                                   {"misses", best_score.misses}};
  return best;
}

Part train_part(Backend& backend, const std::vector<LabelledImage>& images, int filters, json* report,
                std::ostream* log) {
  require(!images.empty(), "train thermal: no images");
  Part p;
  p.bank = learn_bank(images, filters, report);
  if (log != nullptr) *log << "train thermal: bank of " << p.bank.size() << " filters from " << images.size() << " images\n";
  p.rules = choose_rules(backend, images, p.bank, report);
  return p;
}

}  // namespace vkp::thermal
