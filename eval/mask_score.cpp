#include "eval/mask_score.h"

#include "engine/core/error.h"

namespace vkp {

double MaskScore::precision() const {
  const int64_t claimed = true_positive + false_positive;
  return claimed == 0 ? 1.0 : static_cast<double>(true_positive) / static_cast<double>(claimed);
}

double MaskScore::recall() const {
  const int64_t actual = true_positive + false_negative;
  return actual == 0 ? 1.0 : static_cast<double>(true_positive) / static_cast<double>(actual);
}

MaskScore& MaskScore::operator+=(const MaskScore& o) {
  true_positive += o.true_positive;
  false_positive += o.false_positive;
  false_negative += o.false_negative;
  return *this;
}

MaskScore score_mask(const cv::Mat& mask, const cv::Mat& truth) {
  require(mask.type() == CV_8UC1 && truth.channels() == 1, "score_mask: needs single-channel images");
  require(mask.size() == truth.size(), "score_mask: mask is " + std::to_string(mask.cols) + "x" +
                                           std::to_string(mask.rows) + " but the truth is " +
                                           std::to_string(truth.cols) + "x" + std::to_string(truth.rows));
  cv::Mat person = truth != 0, claimed = mask != 0;
  MaskScore s;
  s.true_positive = cv::countNonZero(person & claimed);
  s.false_positive = cv::countNonZero(~person & claimed);
  s.false_negative = cv::countNonZero(person & ~claimed);
  return s;
}

}  // namespace vkp
