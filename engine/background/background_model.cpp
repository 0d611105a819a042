#include "engine/background/background_model.h"

#include <algorithm>
#include <cmath>

#include "engine/background/blob_filter.h"
#include "engine/core/error.h"

namespace vkp {

namespace {

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

// The image's bytes tightly packed (an OpenCV ROI may have row padding).
std::vector<uint8_t> packed_bytes(const cv::Mat& image) {
  const cv::Mat m = image.isContinuous() ? image : image.clone();
  std::vector<uint8_t> out(background_image_bytes(m.total(), m.channels()), 0);
  std::copy(m.data, m.data + m.total() * m.channels(), out.begin());
  return out;
}

}  // namespace

BackgroundModel::BackgroundModel(Backend& backend, ImageShape shape, int channels, const BackgroundParams& params,
                                 std::string name)
    : backend_(backend), settings_(params), name_(std::move(name)) {
  require(shape.width > 0 && shape.height > 0, name_ + ": image size must be positive, got " +
                                                   size_text(shape.width, shape.height));
  require(channels == 1 || channels == 3, name_ + ": images must have 1 or 3 channels, got " + std::to_string(channels));
  params_ = kernel_params(params, shape, channels);
  const size_t n = shape.pixels();
  image_ = backend_.create_buffer(background_image_bytes(n, channels));
  state_ = backend_.create_buffer(background_state_bytes(n, channels));
  labels_ = backend_.create_buffer(gray_bytes(n));
  mask_ = backend_.create_buffer(gray_bytes(n));
  scratch_ = backend_.create_buffer(gray_bytes(n));
}

void BackgroundModel::check_image(const cv::Mat& image) const {
  require(!image.empty(), name_ + ": empty image");
  require(image.depth() == CV_8U, name_ + ": images must be 8-bit");
  require(image.channels() == params_.channels, name_ + ": image has " + std::to_string(image.channels()) +
                                                    " channels but the model has " + std::to_string(params_.channels));
  require(image.cols == params_.shape.width && image.rows == params_.shape.height,
          name_ + ": image is " + size_text(image.cols, image.rows) + " but the model is " +
              size_text(params_.shape.width, params_.shape.height));
}

void BackgroundModel::upload_image(const cv::Mat& image) {
  const std::vector<uint8_t> bytes = packed_bytes(image);
  backend_.upload(*image_, bytes.data(), bytes.size());
}

void BackgroundModel::start(const cv::Mat& image) {
  const std::vector<uint8_t> bytes = packed_bytes(image);
  const size_t values = params_.shape.pixels() * params_.channels;
  const auto var0 = static_cast<uint32_t>(std::lround(settings_.initial_sigma * settings_.initial_sigma * 256));
  std::vector<uint32_t> state(values * kBackgroundStateWords);
  for (size_t i = 0; i < values; ++i) {
    state[i * kBackgroundStateWords] = uint32_t{bytes[i]} << 8;
    state[i * kBackgroundStateWords + 1] = std::clamp(var0, params_.var_min_q8, params_.var_max_q8);
  }
  backend_.upload(*state_, state.data(), state.size() * sizeof(uint32_t));
  learned_ = 1;
}

void BackgroundModel::learn(const cv::Mat& image) {
  require(!pending_, name_ + ": learn() between record() and finish()");
  check_image(image);
  if (learned_ == 0) return start(image);
  // A plain running average of the person-free images (every label treated alike), which turns
  // into the learning rate's exponential forgetting once enough images have been seen.
  BackgroundKernelParams p = params_;
  p.alpha_bg_q12 = p.alpha_fg_q12 = static_cast<uint32_t>(
      std::lround(4096 * std::max(settings_.learning_rate, 1.0 / (learned_ + 1))));
  upload_image(image);
  Frame recording = backend_.begin_frame();
  backend_.background_update(*image_, *labels_, p, *state_);
  recording.submit();
  ++learned_;
}

void BackgroundModel::record_cleaning() {
  // Despeckle, then opening and closing (each square step a pass along the rows and one along
  // the columns), ping-ponging between scratch_ and mask_; cleaned_ is where it ends.
  const Buffer* src = labels_.get();
  auto next = [&]() -> Buffer& { return src == scratch_.get() ? *mask_ : *scratch_; };
  if (settings_.despeckle_neighbours > 0) {
    Buffer& dst = next();
    backend_.mask_despeckle(*src, {params_.shape, settings_.despeckle_neighbours}, dst);
    src = &dst;
  }
  auto step = [&](MorphologyOp op, int radius) {
    for (MorphologyAxis axis : {MorphologyAxis::kRows, MorphologyAxis::kColumns}) {
      Buffer& dst = next();
      backend_.mask_morphology(*src, {params_.shape, op, radius, axis}, dst);
      src = &dst;
    }
  };
  if (settings_.open_radius > 0) {
    step(MorphologyOp::kErode, settings_.open_radius);
    step(MorphologyOp::kDilate, settings_.open_radius);
  }
  if (settings_.close_radius > 0) {
    step(MorphologyOp::kDilate, settings_.close_radius);
    step(MorphologyOp::kErode, settings_.close_radius);
  }
  cleaned_ = src == labels_.get() ? nullptr : src;  // no step at all: finish() thresholds the labels
}

void BackgroundModel::record(const cv::Mat& image) {
  require(backend_.in_frame(), name_ + ": record() outside a frame");
  require(!pending_, name_ + ": record() twice without finish()");
  check_image(image);
  pending_ = true;
  skip_ = learned_ == 0;
  if (skip_) return start(image);
  upload_image(image);
  backend_.background_classify(*image_, *state_, params_, *labels_);
  record_cleaning();
  backend_.background_update(*image_, *labels_, params_, *state_);
}

BackgroundMasks BackgroundModel::finish() {
  require(pending_, name_ + ": finish() without record()");
  pending_ = false;
  const int w = params_.shape.width, h = params_.shape.height;
  BackgroundMasks m;
  m.labels = cv::Mat::zeros(h, w, CV_8UC1);
  m.foreground = cv::Mat::zeros(h, w, CV_8UC1);
  if (skip_) return m;
  const size_t n = params_.shape.pixels();
  backend_.download(*labels_, m.labels.data, n);
  if (cleaned_ != nullptr) {
    backend_.download(*cleaned_, m.foreground.data, n);
  } else {
    m.foreground = (m.labels == kLabelForeground);  // OpenCV's comparison gives 255 / 0
  }
  remove_small_blobs({m.foreground.data, n}, params_.shape, settings_.min_blob_area);
  return m;
}

BackgroundMasks BackgroundModel::apply(const cv::Mat& image) {
  check_image(image);  // before the frame opens, so a bad image leaves the backend as it was
  Frame recording = backend_.begin_frame();
  record(image);
  recording.submit();
  return finish();
}

std::vector<uint32_t> BackgroundModel::state() const {
  std::vector<uint32_t> out(background_state_bytes(params_.shape.pixels(), params_.channels) / sizeof(uint32_t));
  backend_.download(*state_, out.data(), out.size() * sizeof(uint32_t));
  return out;
}

StereoBackground::StereoBackground(Backend& backend, ImageShape shape, const BackgroundParams& params)
    : backend_(backend), left_(backend, shape, 1, params, "left view"), right_(backend, shape, 1, params, "right view") {}

void StereoBackground::learn(const cv::Mat& left, const cv::Mat& right) {
  left_.learn(left);
  right_.learn(right);
}

StereoMasks StereoBackground::apply(const cv::Mat& left, const cv::Mat& right) {
  left_.check_image(left);
  right_.check_image(right);
  Frame recording = backend_.begin_frame();
  left_.record(left);
  right_.record(right);
  times_ = recording.submit();
  StereoMasks m;
  m.left = left_.finish();
  m.right = right_.finish();
  return m;
}

}  // namespace vkp
