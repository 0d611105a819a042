// The training samples of `vkpeople train rdsf`: simulated datasets' frames turned into labelled
// windows (rdsf_samples.h) whose rectangle histograms go into a FeatureTable, plus the frame
// loop that sampling, hard-negative mining and evaluation share.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/kernels/backend.h"
#include "engine/histograms/depth_histograms.h"
#include "engine/rdsf/rdsf_detector.h"
#include "train/rdsf/rdsf_feature_table.h"
#include "train/rdsf/rdsf_samples.h"
#include "train/rdsf/real_adaboost.h"
#include "train/sim_datasets.h"
#include <vkpeople/io.hpp>

namespace vkp::rdsf {

// One frame of a dataset, loaded: depth, truth on the floor, and its integral histogram.
struct LoadedFrame {
  int dataset = 0, frame = 0;
  DepthFrame depth;
  const PinholeCamera* camera = nullptr;
  FloorPlane ground;
  std::vector<TruthOnFloor> people;
  IntegralHistogramShape shape;
  std::vector<uint32_t> integral;
  IntegralHistogramView view() const { return {shape, integral}; }
};

// Calls visit for every frame_step-th frame of every dataset, in order; the integral histogram
// is built on `backend` with the model's binning and lattice step. Throws Error naming the
// dataset folder when it has no ground plane.
void for_each_frame(Backend& backend, const std::vector<SimDataset>& datasets, const Model& model,
                    const SampleOptions& options, int frame_step, const std::function<void(const LoadedFrame&)>& visit);


class TrainingSet {
 public:
  explicit TrainingSet(int bins) : table_(bins) {}

  void add(const IntegralHistogramView& view, const Window& w, int8_t label, SampleKind kind);
  int size() const { return table_.samples(); }
  int count(SampleKind kind) const { return counts_[static_cast<int>(kind)]; }
  const FeatureTable& table() const { return table_; }
  const std::vector<int8_t>& labels() const { return labels_; }

 private:
  FeatureTable table_;
  std::vector<int8_t> labels_;
  std::array<int, 5> counts_{};
};

// The training set as Real AdaBoost sees it: feature p = S of rectangle pair pair_of(p).
class PairFeatures final : public FeatureSource {
 public:
  explicit PairFeatures(const FeatureTable& table) : table_(table) {}
  int samples() const override { return table_.samples(); }
  int features() const override { return kPairs; }
  void values(int feature, std::span<float> out) const override;

 private:
  const FeatureTable& table_;
};

}  // namespace vkp::rdsf
