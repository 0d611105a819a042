// The precision-recall curve of `vkpeople eval --plot FILE.png`, drawn with OpenCV.
#pragma once
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "eval/average_precision.h"

namespace vkp::cli {

// Recall on x, precision on y, both 0..1 with ticks every 0.1, the measured points and the
// interpolated precision that AP integrates; the title carries the AP.
cv::Mat draw_pr_curve(const std::vector<PrPoint>& curve, double ap, const std::string& subtitle);

// Writes the drawing as a PNG, atomically. Throws Error naming path.
void write_pr_curve_png(const std::string& path, const std::vector<PrPoint>& curve, double ap,
                        const std::string& subtitle);

}  // namespace vkp::cli
