#include "pcl_people_peer.h"

#include <stdexcept>
#include <vector>

#include <pcl/io/pcd_io.h>
#include <pcl/people/ground_based_people_detection_app.h>
#include <pcl/point_types.h>

namespace vkp::bench {

using PointT = pcl::PointXYZRGBA;

struct PclPeopleDetector::Impl {
  pcl::PointCloud<PointT>::Ptr cloud{new pcl::PointCloud<PointT>};
  pcl::people::PersonClassifier<pcl::RGB> classifier;
  Eigen::VectorXf ground{4};
};

PclPeopleDetector::PclPeopleDetector(const std::string& pcd_path, const std::string& svm_path, const float ground[4])
    : impl_(std::make_unique<Impl>()) {
  if (pcl::io::loadPCDFile(pcd_path, *impl_->cloud) < 0) throw std::runtime_error(pcd_path + ": PCL cannot read it");
  if (!impl_->classifier.loadSVMFromFile(svm_path))
    throw std::runtime_error(svm_path + ": not PCL's trained person classifier (HOG + linear SVM)");
  impl_->ground << ground[0], ground[1], ground[2], ground[3];
}

PclPeopleDetector::~PclPeopleDetector() = default;

int PclPeopleDetector::detect() {
  // PCL's test/people/test_people_groundBasedPeopleDetectionApp.cpp, parameter for parameter.
  pcl::people::GroundBasedPeopleDetectionApp<PointT> app;
  app.setVoxelSize(0.06f);
  Eigen::Matrix3f intrinsics;
  intrinsics << 525, 0.0, 319.5, 0.0, 525, 239.5, 0.0, 0.0, 1.0;
  app.setIntrinsics(intrinsics);
  app.setClassifier(impl_->classifier);
  app.setPersonClusterLimits(1.3f, 2.3f, 0.1f, 8.0f);
  app.setInputCloud(impl_->cloud);
  app.setGround(impl_->ground);
  std::vector<pcl::people::PersonCluster<PointT>> clusters;
  if (!app.compute(clusters)) throw std::runtime_error("PCL's GroundBasedPeopleDetectionApp::compute failed");
  int people = 0;
  for (const auto& c : clusters) people += c.getPersonConfidence() > -1.5f ? 1 : 0;
  return people;
}

}  // namespace vkp::bench
