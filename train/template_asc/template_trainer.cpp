#include "train/template_asc/template_trainer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "engine/core/error.h"
#include "engine/stereo/subtraction_stereo.h"
#include "engine/template_asc/adaptive_windows.h"
#include "engine/template_asc/template_detector.h"
#include "engine/template_asc/window_clusters.h"
#include "eval/frame_matching.h"
#include "kernels_cpu/edge_gradients.h"
#include "kernels_cpu/integral_image.h"
#include "kernels_cpu/template_scores.h"
#include "train/sim_datasets.h"

namespace vkp::tmpl {

namespace {

using nlohmann::json;

// One frame as the trainer reads it: subtraction stereo's result, the gradient planes and their
// integral images (the CPU references of the detector's kernels).
struct FramePlanes {
  SubtractionResult stereo;
  std::vector<uint16_t> vertical, horizontal;
  std::vector<uint32_t> gradient_integral, mask_integral;
  ImageShape shape;
};

FramePlanes planes_of(SubtractionStereo& stereo, const StereoPair& views, bool mask_gradients) {
  FramePlanes f;
  f.shape = views.left.shape;
  f.stereo = stereo.compute(views.left, views.right);
  const size_t n = f.shape.pixels();
  f.vertical.resize(n);
  f.horizontal.resize(n);
  const cv::Mat& fg = f.stereo.masks.left.foreground;
  cpu::edge_gradients(views.left.pixels, mask_gradients ? std::span<const uint8_t>(fg.data, n) : std::span<const uint8_t>(),
                      f.shape, f.vertical, f.horizontal);
  f.gradient_integral.resize(integral_image_bytes(f.shape) / 4);
  f.mask_integral.resize(f.gradient_integral.size());
  const std::span<const uint8_t> vertical_bytes(reinterpret_cast<const uint8_t*>(f.vertical.data()), 2 * n);
  cpu::integral_image(vertical_bytes, {f.shape, IntegralInput::Plane16}, f.gradient_integral);
  std::vector<uint8_t> ones(n);
  for (size_t i = 0; i < n; ++i) ones[i] = fg.data[i] != 0 ? 1 : 0;
  cpu::integral_image(ones, {f.shape, IntegralInput::Gray8}, f.mask_integral);
  return f;
}

TemplateScoreParams asc_params(const Model& m, const ImageShape& shape) {
  TemplateScoreParams p;
  p.image = shape;
  p.templates = 1;
  p.asc_upper_percent = m.asc.upper_percent;
  p.asc_step = m.asc.step_px;
  p.asc_edge = m.asc.edge;
  return p;
}

ImageBox image_box(const TemplateWindow& w) {
  return {static_cast<double>(w.x), static_cast<double>(w.y), static_cast<double>(w.w), static_cast<double>(w.h)};
}

bool inside_image(const TemplateWindow& w, const ImageShape& s) {
  return w.x > 0 && w.y > 0 && w.x + w.w < s.width && w.y + w.h < s.height;
}

struct Sequence {
  SimDataset dataset;
  StereoRig rig;
  FloorPlane floor;
  StereoPair background;
};

Sequence open_sequence(const SimDataset& d) {
  require(d.camera.stereo.has_value(), d.dir + ": the dataset has no stereo rig (scenario " + d.scenario + ")");
  return {d, *d.camera.stereo, *d.truth.ground_plane, read_background_views(d)};
}

// Per code, how many windows hold it.
void count_codes(const std::array<uint32_t, kAscSetWords>& set, std::vector<int>& counts) {
  for (int c = 0; c < kAscCodes; ++c)
    if ((set[c / 32] >> (c % 32)) & 1u) ++counts[c];
}

struct Accumulated {
  std::array<std::array<double, kTemplateFeatureLength>, 3> sums{};
  std::array<int, 3> samples{};
  std::vector<int> person_codes = std::vector<int>(kAscCodes, 0), negative_codes = std::vector<int>(kAscCodes, 0);
  int persons = 0, negatives = 0;
};

void accumulate_frame(const FramePlanes& f, const FrameDetections& truth, const Sequence& s, const TrainOptions& o,
                      int frame_index, Accumulated& acc) {
  const TemplateScoreParams p = asc_params(o.start, f.shape);
  const cpu::TemplateInputs in{f.gradient_integral, f.mask_integral, f.horizontal, {}, {}, {}};
  std::vector<ImageBox> truth_boxes;
  const double k = o.start.windows.decimation;
  for (const Detection& t : truth.detections) {
    truth_boxes.push_back({t.box.u / k, t.box.v / k, t.box.w / k, t.box.h / k});
    if (t.visible.value_or(1.0) < o.template_min_visible) continue;
    const std::optional<TemplateWindow> w = person_window(s.floor.project(t.center), s.rig.left, s.floor, o.start.windows);
    if (!w || !inside_image(*w, f.shape) || w->h < o.start.windows.min_height_px) continue;
    const int c = pose_class(t.pose, t.facing_deg.value_or(0.0));
    if (c >= 0) {
      const auto feature = cpu::accumulated_features(f.gradient_integral, f.shape.width, *w);
      for (int k = 0; k < kTemplateFeatureLength; ++k) acc.sums[c][k] += feature[k];
      ++acc.samples[c];
    }
    uint32_t keypoints = 0;
    count_codes(cpu::asc_code_set(in, p, *w, &keypoints), acc.person_codes);
    ++acc.persons;
  }
  // Negatives: the scan's own windows that overlap nobody, a few per frame, spread over the scan.
  const GrayImage fg = to_gray_image(f.stereo.masks.left.foreground);
  const std::vector<ScanWindow> scan = foreground_windows(f.stereo.disparity, fg, s.rig, s.floor, o.start.windows);
  std::vector<TemplateWindow> negatives;
  for (const ScanWindow& w : scan) {
    double best = 0;
    for (const ImageBox& b : truth_boxes) best = std::max(best, box_iou(b, image_box(w.box)));
    if (best < o.negative_iou) negatives.push_back(w.box);
  }
  const size_t take = std::min<size_t>(negatives.size(), 40);
  for (size_t k = 0; k < take; ++k) {
    const TemplateWindow& w = negatives[(k * negatives.size() / take + static_cast<size_t>(frame_index)) % negatives.size()];
    uint32_t keypoints = 0;
    count_codes(cpu::asc_code_set(in, p, w, &keypoints), acc.negative_codes);
    ++acc.negatives;
  }
}

std::array<float, kTemplateFeatureLength> normalised(const std::array<double, kTemplateFeatureLength>& sum, int n) {
  std::array<float, kTemplateFeatureLength> out{};
  const auto part = [&](int first, int len) {
    double lo = 1e300, hi = -1e300;
    for (int i = first; i < first + len; ++i) lo = std::min(lo, sum[i] / n), hi = std::max(hi, sum[i] / n);
    for (int i = first; i < first + len; ++i)
      out[i] = hi > lo ? static_cast<float>((sum[i] / n - lo) / (hi - lo)) : 0.0f;
  };
  part(0, kTemplateColumns);
  part(kTemplateColumns, kTemplateRows);
  return out;
}

// --- threshold choice on calibration frames ---

struct CalibrationWindow {
  TemplateWindow box;
  float r = 0;
  int kinds = 0;
};

struct CalibrationFrame {
  std::vector<CalibrationWindow> windows;
  std::vector<ImageBox> truths;
  std::vector<bool> cared;  // seen well enough to be found
};

struct Counts {
  int tp = 0, fp = 0, fn = 0;
  double f1() const { return tp == 0 ? 0.0 : 2.0 * tp / (2.0 * tp + fp + fn); }
};

// Clusters of the positive windows, largest first, counted against the truth for each minimum
// support: a cluster box takes the unmatched person it overlaps most (IoU >= min_iou); one that
// takes only a person seen too little to count is neither right nor wrong.
void count_frame(const CalibrationFrame& f, const std::vector<TemplateWindow>& positives,
                 const std::vector<int>& supports, double min_iou, std::vector<Counts>& out) {
  std::vector<WindowCluster> clusters = cluster_windows(positives);
  std::sort(clusters.begin(), clusters.end(),
            [](const WindowCluster& a, const WindowCluster& b) { return a.members.size() > b.members.size(); });
  for (size_t s = 0; s < supports.size(); ++s) {
    std::vector<bool> taken(f.truths.size(), false);
    Counts& c = out[s];
    for (const WindowCluster& cl : clusters) {
      if (static_cast<int>(cl.members.size()) < supports[s]) break;
      int best = -1;
      double best_iou = min_iou;
      for (size_t t = 0; t < f.truths.size(); ++t) {
        const double iou = taken[t] ? 0.0 : box_iou(f.truths[t], image_box(cl.box));
        if (iou >= best_iou) best = static_cast<int>(t), best_iou = iou;
      }
      if (best < 0) ++c.fp;
      else {
        taken[best] = true;
        if (f.cared[best]) ++c.tp;
      }
    }
    for (size_t t = 0; t < f.truths.size(); ++t) c.fn += f.cared[t] && !taken[t] ? 1 : 0;
  }
}

const std::vector<int> kSupports = {1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96};

struct Choice {
  double th1 = 0, th2 = 0;
  int support = 1;
  Counts counts;
};

template <class Positive>
std::vector<Counts> counts_for(const std::vector<CalibrationFrame>& frames, double min_iou, Positive positive) {
  std::vector<Counts> total(kSupports.size());
  for (const CalibrationFrame& f : frames) {
    std::vector<TemplateWindow> pos;
    for (const CalibrationWindow& w : f.windows)
      if (positive(w)) pos.push_back(w.box);
    count_frame(f, pos, kSupports, min_iou, total);
  }
  return total;
}

void consider(const std::vector<Counts>& counts, double th1, double th2, Choice& best) {
  for (size_t s = 0; s < counts.size(); ++s)
    if (counts[s].f1() > best.counts.f1() + 1e-12) best = {th1, th2, kSupports[s], counts[s]};
}

json choice_json(const Choice& c) {
  const double p = c.counts.tp + c.counts.fp > 0 ? static_cast<double>(c.counts.tp) / (c.counts.tp + c.counts.fp) : 0;
  const double r = c.counts.tp + c.counts.fn > 0 ? static_cast<double>(c.counts.tp) / (c.counts.tp + c.counts.fn) : 0;
  return {{"th1", c.th1},          {"th2", c.th2},         {"min_support", c.support}, {"tp", c.counts.tp},
          {"fp", c.counts.fp},     {"fn", c.counts.fn},    {"precision", p},           {"recall", r},
          {"f1", c.counts.f1()}};
}

double grid(int k) { return std::round(k * 5.0) / 100.0; }  // k * 0.05 without drift

}  // namespace

int pose_class(const std::string& pose, double facing_deg) {
  if (pose == "front" || pose == "back") return 0;
  if (pose == "side") return 1;
  if (pose == "walking" || pose == "carrying") return 2;
  if (pose == "sitting") return -1;
  return facing_deg < 45 || facing_deg > 135 ? 0 : 1;
}

const char* pose_class_name(int c) {
  switch (c) {
    case 0: return "front_back";
    case 1: return "side";
    default: return "walking";
  }
}

std::vector<uint16_t> choose_codebook(const std::vector<int>& person, int persons, const std::vector<int>& negative,
                                      int negatives, int size) {
  require(persons > 0, "train template: no person windows to build the asc codebook from");
  std::vector<std::pair<double, int>> ranked;
  for (int c = 1; c < kAscCodes - 1; ++c) {
    const double gain = static_cast<double>(person[c]) / persons -
                        (negatives > 0 ? static_cast<double>(negative[c]) / negatives : 0.0);
    ranked.push_back({-gain, c});
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<uint16_t> out;
  for (int k = 0; k < size && k < static_cast<int>(ranked.size()); ++k) out.push_back(static_cast<uint16_t>(ranked[k].second));
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

TrainResult train_with_mask(Backend& backend, const TrainOptions& o, bool mask_gradients, std::ostream* log) {
  require(!o.data.empty(), "train template: --data: no training datasets");
  require(!o.calibration.empty(), "train template: --calibration: no calibration datasets");
  require(o.frame_step >= 1, "train template: frame_step must be >= 1");
  require(o.codebook_size >= 1 && o.codebook_size <= kMaxCodebook, "train template: codebook_size must be 1..32");
  TrainResult r;
  Model& m = r.model;
  m = o.start;
  m.mask_gradients = mask_gradients;
  const BlockMatchParams bm_defaults = default_block_match_params({1, 1}, 32);

  Accumulated acc;
  int training_frames = 0;
  const int k = m.windows.decimation;
  for (const SimDataset& d : open_datasets(o.data, "--data")) {
    // The training frames at the model's decimation, as the detector will see them.
    Sequence s = open_sequence(d);
    s.background = decimated(s.background, k);
    s.rig = decimated(s.rig, k);
    BlockMatchParams bm = bm_defaults;
    bm.shape = s.background.left.shape;
    bm.max_disparity = std::max(4, bm.max_disparity / k);
    SubtractionStereo stereo(backend, bm);
    stereo.learn(s.background.left, s.background.right);
    for (size_t i = 0; i < d.frames.size(); i += static_cast<size_t>(o.frame_step)) {
      const StereoPair views = decimated(read_stereo_pair(d.frames[i].path("left"), d.frames[i].path("right")), k);
      const FramePlanes f = planes_of(stereo, views, m.mask_gradients);
      accumulate_frame(f, d.truth.frames.at(i), s, o, static_cast<int>(i), acc);
      ++training_frames;
    }
    if (log) *log << "vkpeople: train template: " << d.dir << ": " << acc.persons << " person windows so far\n";
  }
  m.templates.clear();
  json samples = json::object();
  for (int c = 0; c < 3; ++c) {
    samples[pose_class_name(c)] = acc.samples[c];
    if (acc.samples[c] < o.min_template_samples) continue;
    m.templates.push_back({pose_class_name(c), normalised(acc.sums[c], acc.samples[c]), acc.samples[c]});
  }
  require(!m.templates.empty(), "train template: --data: no pose seen in " + std::to_string(o.min_template_samples) +
                                    " well-visible people: nothing to average into a template");
  m.codebook = choose_codebook(acc.person_codes, acc.persons, acc.negative_codes, acc.negatives, o.codebook_size);
  m.asc.min_kinds = static_cast<int>(m.codebook.size()) / 2 + 1;  // more than half (seed 000)
  json codebook = json::array();
  for (uint16_t c : m.codebook)
    codebook.push_back({{"code", c},
                        {"person_share", static_cast<double>(acc.person_codes[c]) / acc.persons},
                        {"negative_share", acc.negatives ? static_cast<double>(acc.negative_codes[c]) / acc.negatives : 0.0}});
  r.report["training"] = {{"datasets", o.data},         {"frames", training_frames}, {"frame_step", o.frame_step},
                          {"template_samples", samples}, {"person_windows", acc.persons},
                          {"negative_windows", acc.negatives}, {"codebook", codebook}};

  // Every calibration window's R and asc kinds, once; then the thresholds searched on them.
  std::vector<CalibrationFrame> frames;
  for (const SimDataset& d : open_datasets(o.calibration, "--calibration")) {
    const Sequence s = open_sequence(d);
    Detector detector(backend, m, {Scan::Foreground, Classifier::AscOnly, bm_defaults.max_disparity, std::nullopt});
    detector.learn(s.background);
    for (size_t i = 0; i < d.frames.size(); ++i) {
      const StereoPair views = read_stereo_pair(d.frames[i].path("left"), d.frames[i].path("right"));
      const FrameResult fr = detector.detect(views, s.rig, s.floor);
      CalibrationFrame cf;
      for (const WindowResult& w : fr.windows)
        cf.windows.push_back({w.window.box, w.score.best, static_cast<int>(w.score.asc_kinds)});
      for (const Detection& t : d.truth.frames.at(i).detections) {
        cf.truths.push_back(t.box);
        cf.cared.push_back(t.visible.value_or(1.0) >= o.min_visible);
      }
      frames.push_back(std::move(cf));
    }
  }
  Choice both, template_only, asc_only;
  for (int k1 = 0; k1 <= 16; ++k1)
    for (int k2 = -6; k2 <= k1; ++k2) {
      const double th1 = grid(k1), th2 = grid(k2);
      consider(counts_for(frames, o.min_iou,
                          [&](const CalibrationWindow& w) {
                            return w.r > th1 || (w.r > th2 && w.kinds >= m.asc.min_kinds);
                          }),
               th1, th2, both);
    }
  for (int k = -6; k <= 16; ++k) {
    const double th = grid(k);
    consider(counts_for(frames, o.min_iou, [&](const CalibrationWindow& w) { return w.r > th; }), th, th,
             template_only);
  }
  consider(counts_for(frames, o.min_iou, [&](const CalibrationWindow& w) { return w.kinds >= m.asc.min_kinds; }), 0, 0,
           asc_only);
  m.th1 = both.th1;
  m.th2 = both.th2;
  m.template_only_th = template_only.th1;
  m.min_support = both.support;
  m.template_only_support = template_only.support;
  m.asc_only_support = asc_only.support;
  r.report["calibration"] = {{"datasets", o.calibration}, {"frames", frames.size()},
                             {"min_iou", o.min_iou},      {"min_visible", o.min_visible},
                             {"both", choice_json(both)}, {"template_only", choice_json(template_only)},
                             {"asc_only", choice_json(asc_only)}};
  if (log)
    *log << "vkpeople: train template: calibration F1 " << both.counts.f1() << " at th1 " << m.th1 << ", th2 "
         << m.th2 << ", min_support " << m.min_support << " (template alone " << template_only.counts.f1()
         << ", asc alone " << asc_only.counts.f1() << ")\n";
  m.validate("train template");
  return r;
}

}  // namespace

TrainResult train_template(Backend& backend, const TrainOptions& o, std::ostream* log) {
  require(!o.mask_choices.empty(), "train template: no gradient mask choice to try");
  std::optional<TrainResult> best;
  json tried = json::array();
  for (const bool mask : o.mask_choices) {
    TrainResult r = train_with_mask(backend, o, mask, log);
    const double f1 = r.report["calibration"]["both"]["f1"].get<double>();
    tried.push_back({{"mask_gradients", mask}, {"calibration_f1", f1}});
    if (log) *log << "vkpeople: train template: gradients " << (mask ? "of the foreground" : "of the whole view")
                  << ": calibration F1 " << f1 << "\n";
    if (!best || f1 > best->report["calibration"]["both"]["f1"].get<double>() + 1e-12) best = std::move(r);
  }
  best->report["mask_choices"] = tried;
  return std::move(*best);
}

}  // namespace vkp::tmpl
