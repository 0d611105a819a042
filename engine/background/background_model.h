// Background subtraction for the stereo views (METHODS.md A.1, "subtraction stereo"): a
// per-pixel running mean and variance kept on a Backend, an adaptive k-sigma threshold,
// selective update, shadow suppression and mask cleaning. The method as built, with its
// equations and parameters: docs/methods/background_subtraction.md.
//
//   BackgroundModel model(backend, {640, 480}, 1);
//   model.learn(empty_view);                 // or let the first apply() start the model
//   BackgroundMasks m = model.apply(frame);  // m.foreground: 255 = person, 0 = not
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "engine/background/background_params.h"
#include "engine/kernels/backend.h"

namespace vkp {

struct BackgroundMasks {
  cv::Mat labels;      // CV_8UC1, the classification: kLabelBackground / kLabelShadow / kLabelForeground
  cv::Mat foreground;  // CV_8UC1, cleaned (open, close, small blobs removed): 255 or 0
};

class BackgroundModel {
 public:
  // `name` says which view it models in error messages ("left view").
  BackgroundModel(Backend& backend, ImageShape shape, int channels, const BackgroundParams& params = {},
                  std::string name = "background model");

  // Learns from a person-free image: the first sets the mean (and initial_sigma), each later one
  // averages in at rate max(learning_rate, 1 / (images so far + 1)).
  void learn(const cv::Mat& image);
  // Labels and cleans the image's foreground, then updates the model with it (selective update).
  // Before any learn(), the first image starts the model and comes back all background.
  BackgroundMasks apply(const cv::Mat& image);

  // The two halves of apply(), for recording several models in one submission (StereoBackground):
  // record() inside an open frame, finish() after submit().
  void record(const cv::Mat& image);
  BackgroundMasks finish();

  bool started() const { return learned_ > 0; }
  ImageShape shape() const { return params_.shape; }
  int channels() const { return params_.channels; }
  const BackgroundParams& params() const { return settings_; }
  std::vector<uint32_t> state() const;  // mean, var per pixel and channel (background_kernels.h)

  // Throws a one-line Error naming the model when the image is empty, not 8-bit, or of another
  // size or channel count than the model.
  void check_image(const cv::Mat& image) const;

 private:
  void upload_image(const cv::Mat& image);
  void start(const cv::Mat& image);
  void record_cleaning();

  Backend& backend_;
  BackgroundParams settings_;
  BackgroundKernelParams params_;
  std::string name_;
  std::unique_ptr<Buffer> image_, state_, labels_, mask_, scratch_;
  int learned_ = 0;         // person-free images (or first frames) learned
  bool pending_ = false;    // record() called, finish() not yet
  bool skip_ = false;       // the recorded frame only started the model
  const Buffer* cleaned_ = nullptr;  // where the recorded cleaning ends; nullptr: no cleaning
};

struct StereoMasks {
  BackgroundMasks left, right;
};

// One model per view, both recorded into one submission per frame.
class StereoBackground {
 public:
  StereoBackground(Backend& backend, ImageShape shape, const BackgroundParams& params = {});
  void learn(const cv::Mat& left, const cv::Mat& right);
  StereoMasks apply(const cv::Mat& left, const cv::Mat& right);
  const BackgroundModel& left() const { return left_; }
  const BackgroundModel& right() const { return right_; }
  // The kernels' device times of the last apply().
  const std::vector<KernelTime>& last_times() const { return times_; }

 private:
  Backend& backend_;
  BackgroundModel left_, right_;
  std::vector<KernelTime> times_;
};

}  // namespace vkp
