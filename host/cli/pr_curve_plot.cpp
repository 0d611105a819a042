#include "host/cli/pr_curve_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "engine/core/error.h"
#include "engine/io/file_io.h"
#include "engine/io/image_file.h"

namespace vkp::cli {

namespace {

// The canvas and the plot area inside it, in pixels.
constexpr int kWidth = 720, kHeight = 560;
constexpr int kLeft = 90, kRight = 690, kTop = 70, kBottom = 480;
const cv::Scalar kBlack(0, 0, 0), kGrid(225, 225, 225), kEnvelope(170, 90, 20), kPoints(0, 140, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Point to_pixel(double recall, double precision) {
  return {static_cast<int>(std::lround(kLeft + recall * (kRight - kLeft))),
          static_cast<int>(std::lround(kBottom - precision * (kBottom - kTop)))};
}

// Text centred horizontally on x with its baseline at y.
void put_centred(cv::Mat& img, const std::string& text, int x, int y, double scale, int thickness = 1) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  cv::putText(img, text, {x - size.width / 2, y}, kFont, scale, kBlack, thickness, cv::LINE_AA);
}

std::string label(double v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

void draw_axes(cv::Mat& img) {
  for (int k = 0; k <= 10; ++k) {
    const double v = k / 10.0;
    const cv::Point x_at = to_pixel(v, 0), y_at = to_pixel(0, v);
    cv::line(img, x_at, to_pixel(v, 1), kGrid, 1);
    cv::line(img, y_at, to_pixel(1, v), kGrid, 1);
    const int tick = k % 2 == 0 ? 8 : 4;  // labelled ticks every 0.2
    cv::line(img, x_at, x_at + cv::Point(0, tick), kBlack, 1);
    cv::line(img, y_at, y_at - cv::Point(tick, 0), kBlack, 1);
    if (k % 2 != 0) continue;
    put_centred(img, label(v), x_at.x, x_at.y + 26, 0.45);
    cv::putText(img, label(v), y_at + cv::Point(-44, 5), kFont, 0.45, kBlack, 1, cv::LINE_AA);
  }
  cv::rectangle(img, to_pixel(0, 1), to_pixel(1, 0), kBlack, 1);
}

// OpenCV draws text horizontally only: the y label is drawn on its own and turned.
void draw_vertical_label(cv::Mat& img, const std::string& text, int x, int y_centre) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, 0.6, 1, &baseline);
  cv::Mat strip(size.height + baseline + 4, size.width + 4, img.type(), cv::Scalar::all(255));
  cv::putText(strip, text, {2, size.height + 2}, kFont, 0.6, kBlack, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  turned.copyTo(img(cv::Rect(x, y_centre - turned.rows / 2, turned.cols, turned.rows)));
}

// The interpolated precision AP integrates: over (R_{k-1}, R_k], the best precision at R_k or beyond.
void draw_envelope(cv::Mat& img, const std::vector<PrPoint>& curve) {
  double best = 0, previous_recall = 0;
  std::vector<double> envelope(curve.size());
  for (size_t k = curve.size(); k-- > 0;) envelope[k] = best = std::max(best, curve[k].precision);
  for (size_t k = 0; k < curve.size(); ++k) {
    cv::line(img, to_pixel(previous_recall, envelope[k]), to_pixel(curve[k].recall, envelope[k]), kEnvelope, 2,
             cv::LINE_AA);
    if (k + 1 < curve.size())
      cv::line(img, to_pixel(curve[k].recall, envelope[k]), to_pixel(curve[k].recall, envelope[k + 1]), kEnvelope,
               2, cv::LINE_AA);
    previous_recall = curve[k].recall;
  }
}

void draw_points(cv::Mat& img, const std::vector<PrPoint>& curve) {
  for (size_t k = 0; k < curve.size(); ++k) {
    const cv::Point p = to_pixel(curve[k].recall, curve[k].precision);
    if (k > 0) cv::line(img, to_pixel(curve[k - 1].recall, curve[k - 1].precision), p, kPoints, 1, cv::LINE_AA);
    cv::circle(img, p, 3, kPoints, cv::FILLED, cv::LINE_AA);
  }
}

void draw_legend(cv::Mat& img) {
  const cv::Point at(kLeft + 12, kBottom - 40);
  cv::line(img, at, at + cv::Point(24, 0), kEnvelope, 2, cv::LINE_AA);
  cv::putText(img, "interpolated (AP)", at + cv::Point(32, 5), kFont, 0.45, kBlack, 1, cv::LINE_AA);
  cv::circle(img, at + cv::Point(12, 20), 3, kPoints, cv::FILLED, cv::LINE_AA);
  cv::putText(img, "per score threshold", at + cv::Point(32, 25), kFont, 0.45, kBlack, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat draw_pr_curve(const std::vector<PrPoint>& curve, double ap, const std::string& subtitle) {
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar::all(255));
  draw_axes(img);
  put_centred(img, "recall", (kLeft + kRight) / 2, kBottom + 60, 0.6);
  draw_vertical_label(img, "precision", 12, (kTop + kBottom) / 2);
  char title[64];
  if (std::isnan(ap)) std::snprintf(title, sizeof title, "Precision-recall, AP = n/a");
  else std::snprintf(title, sizeof title, "Precision-recall, AP = %.3f", ap);
  put_centred(img, title, kWidth / 2, 30, 0.7, 2);
  put_centred(img, subtitle, kWidth / 2, 54, 0.45);
  const bool drawable = !curve.empty() && !std::isnan(curve.front().recall);
  if (drawable) {
    draw_envelope(img, curve);
    draw_points(img, curve);
  }
  draw_legend(img);
  return img;
}

void write_pr_curve_png(const std::string& path, const std::vector<PrPoint>& curve, double ap,
                        const std::string& subtitle) {
  require(lower_extension(path) == ".png", "--plot: " + path + ": the file name must end in .png");
  const cv::Mat img = draw_pr_curve(curve, ap, subtitle);
  write_image_atomically(path, img, "--plot: ");
}

}  // namespace vkp::cli
