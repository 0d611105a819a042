#include "train/planview/svm_training.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <opencv2/ml.hpp>

#include "engine/core/error.h"

namespace vkp::planview {

namespace {

void learn_scaling(const std::vector<Sample>& samples, Model& model) {
  const size_t n = static_cast<size_t>(model.features());
  model.scale_min.assign(n, std::numeric_limits<double>::infinity());
  model.scale_max.assign(n, -std::numeric_limits<double>::infinity());
  for (const Sample& s : samples)
    for (size_t i = 0; i < n; ++i) {
      model.scale_min[i] = std::min(model.scale_min[i], s.features[i]);
      model.scale_max[i] = std::max(model.scale_max[i], s.features[i]);
    }
}

cv::Mat scaled_rows(const std::vector<Sample>& samples, const Model& model) {
  cv::Mat x(static_cast<int>(samples.size()), model.features(), CV_32F);
  for (size_t r = 0; r < samples.size(); ++r) {
    const std::vector<double> v = model.scaled(samples[r].features);
    for (size_t i = 0; i < v.size(); ++i) x.at<float>(static_cast<int>(r), static_cast<int>(i)) = static_cast<float>(v[i]);
  }
  return x;
}

// Support vectors (scaled features in [-1, 1]) and coefficients to 6 decimals: the model file
// stays small (thousands of 16-number vectors), and the classification is checked after it.
double six_decimals(double v) { return std::round(v * 1e6) / 1e6; }

// OpenCV's decision functions, one per pair of classes in the order (0,1), (0,2), (1,2), each
// voting for its first class when positive (ml::SVM's predict).
Svm export_svm(const cv::Ptr<cv::ml::SVM>& svm) {
  Svm out;
  out.gamma = svm->getGamma();
  const cv::Mat sv = svm->getSupportVectors();
  for (int r = 0; r < sv.rows; ++r) {
    std::vector<double> v(static_cast<size_t>(sv.cols));
    for (int c = 0; c < sv.cols; ++c) v[static_cast<size_t>(c)] = six_decimals(sv.at<float>(r, c));
    out.support_vectors.push_back(std::move(v));
  }
  int k = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j, ++k) {
      cv::Mat alpha, index;
      DecisionFunction f;
      f.classes[0] = i;
      f.classes[1] = j;
      f.rho = svm->getDecisionFunction(k, alpha, index);
      for (int a = 0; a < alpha.cols * alpha.rows; ++a) f.alpha.push_back(six_decimals(alpha.at<double>(a)));
      for (int a = 0; a < index.cols * index.rows; ++a) f.index.push_back(index.at<int>(a));
      out.decisions.push_back(std::move(f));
    }
  return out;
}

}  // namespace

Confusion confusion_of(const Model& model, const std::vector<Sample>& samples) {
  Confusion c{};
  for (const Sample& s : samples) ++c[static_cast<size_t>(s.label)][static_cast<size_t>(model.classify(model.scaled(s.features)))];
  return c;
}

SvmTraining train_svm(const std::vector<Sample>& samples, int folds, uint64_t seed, Model& model) {
  int counts[3] = {0, 0, 0};
  for (const Sample& s : samples) {
    require(s.label >= 0 && s.label < 3, "train planview: a sample has no class");
    require(s.features.size() == static_cast<size_t>(model.features()), "train planview: a sample has the wrong size");
    ++counts[s.label];
  }
  for (int c = 0; c < 3; ++c)
    require(counts[c] >= folds, std::string("train planview: too few ") + class_name(c) + " samples (" +
                                    std::to_string(counts[c]) + ") for " + std::to_string(folds) + "-fold cross-validation");
  learn_scaling(samples, model);
  const cv::Mat x = scaled_rows(samples, model);
  cv::Mat y(static_cast<int>(samples.size()), 1, CV_32S);
  for (size_t r = 0; r < samples.size(); ++r) y.at<int>(static_cast<int>(r)) = samples[r].label;

  cv::theRNG() = cv::RNG(seed);
  cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::RBF);
  svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 10000, 1e-6));
  const cv::Ptr<cv::ml::TrainData> data = cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y);
  require(svm->trainAuto(data, folds), "train planview: OpenCV's SVM did not train");

  SvmTraining out;
  out.c = svm->getC();
  out.gamma = svm->getGamma();
  out.folds = folds;
  model.svm = export_svm(svm);
  out.support_vectors = static_cast<int>(model.svm.support_vectors.size());
  cv::Mat predicted;
  svm->predict(x, predicted);
  for (size_t r = 0; r < samples.size(); ++r) {
    const std::vector<double> v = model.scaled(samples[r].features);
    if (model.classify(v) != static_cast<int>(predicted.at<float>(static_cast<int>(r)))) ++out.export_disagreements;
  }
  out.training = confusion_of(model, samples);
  return out;
}

}  // namespace vkp::planview
