// OpenCV's HOG people detector (Dalal and Triggs; OpenCV's default linear SVM, 64 x 128 window,
// detectMultiScale with its defaults): seed 000's reference row, run on the left view. Its image
// boxes are placed in 3D by the floor under their bottom centre, since HOG sees no depth.
#pragma once
#include <vector>

#include <opencv2/objdetect.hpp>

#include <vkpeople/detections.hpp>
#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

namespace vkp::bench {

class HogPeoplePeer {
 public:
  // upscale: the view is enlarged by this factor first (1: as the camera gives it).
  explicit HogPeoplePeer(double upscale = 1.0);
  // The people in the left view: boxes in the view's pixels, score = the SVM's weight.
  std::vector<Detection> detect(const GrayImage& left, const PinholeCamera& camera, const FloorPlane& floor);

 private:
  cv::HOGDescriptor hog_;
  double upscale_;
};

}  // namespace vkp::bench
