// PCL's ground-based people detector (pcl::people::GroundBasedPeopleDetectionApp, Munaro et al.),
// the peer of the RDSF detector's benchmark, behind a small interface so that only
// bench/pcl_people_peer.cpp sees PCL's headers. Built only when CMake finds PCL's people module
// (VKP_HAVE_PCL); PCL is an optional dependency of the benchmarks alone.
#pragma once
#include <memory>
#include <string>

namespace vkp::bench {

class PclPeopleDetector {
 public:
  // The cloud as PCL reads it (pcl::io::loadPCDFile), the HOG+SVM person classifier file PCL
  // trained (people/data/trainedLinearSVMForPeopleDetectionWithHOG.yaml of PCL's sources) and
  // the floor plane in PCL's sign (a x + b y + c z + d = 0 with d < 0 for a camera above it).
  // The parameters are those of PCL's own test of this frame (test/people/). Throws
  // std::runtime_error naming the file that does not load.
  PclPeopleDetector(const std::string& pcd_path, const std::string& svm_path, const float ground[4]);
  ~PclPeopleDetector();

  // One detection on the loaded cloud: the clusters PCL finds, and how many of them its HOG
  // classifier confirms (confidence above PCL's test threshold, -1.5).
  int detect();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vkp::bench
