#include "train/rdsf/rdsf_training_set.h"

#include "engine/core/error.h"
#include <vkpeople/io.hpp>

namespace vkp::rdsf {

void for_each_frame(Backend& backend, const std::vector<SimDataset>& datasets, const Model& model,
                    const SampleOptions& options, int frame_step, const std::function<void(const LoadedFrame&)>& visit) {
  require(frame_step >= 1, "frame step must be at least 1");
  std::unique_ptr<DepthHistograms> hist;
  for (size_t d = 0; d < datasets.size(); ++d) {
    const SimDataset& ds = datasets[d];
    const PinholeCamera& camera = ds.camera.depth;
    for (size_t i = 0; i < ds.frames.size(); i += frame_step) {
      LoadedFrame f;
      f.dataset = static_cast<int>(d);
      f.frame = ds.frames[i].index;
      f.depth = read_depth_png(ds.frames[i].path("depth"), camera.intrinsics());
      f.camera = &camera;
      f.ground = *ds.truth.ground_plane;
      f.people = truth_on_floor(ds.truth.frames.at(i), f.ground, options);
      if (!hist || hist->shape().width != f.depth.width || hist->shape().height != f.depth.height)
        hist = std::make_unique<DepthHistograms>(backend, f.depth.width, f.depth.height, model.binning,
                                                 model.histogram_step);
      hist->compute(f.depth);
      f.shape = hist->shape();
      f.integral = hist->download_integral();
      visit(f);
    }
  }
}

void TrainingSet::add(const IntegralHistogramView& view, const Window& w, int8_t label, SampleKind kind) {
  table_.add(view, w.cells);
  labels_.push_back(label);
  ++counts_[static_cast<int>(kind)];
}

void PairFeatures::values(int feature, std::span<float> out) const {
  const auto [a, b] = pair_of(feature);
  table_.pair_values(a, b, out);
}

}  // namespace vkp::rdsf
