#include "host/tracking/track_frame.h"

#include "engine/core/error.h"
#include "engine/geometry/projection.h"
#include "host/tracking/hue_histogram.h"

namespace vkp::tracking {

TrackFrame track_frame_of(const std::optional<Pose>& camera_to_world, const std::optional<FloorPlane>& ground,
                          const std::string& where) {
  if (camera_to_world) return {*camera_to_world};
  require(ground.has_value(), where + ": no camera_to_world and no ground_plane: the tracker needs one of them to "
                                      "know where the floor is");
  return {floor_to_camera(*ground).inverse()};
}

Eigen::Matrix2d MeasurementNoise::covariance(const Eigen::Vector2d& p, const Eigen::Vector2d& foot) const {
  const Eigen::Vector2d ray = p - foot;
  const double r = ray.norm();
  const Eigen::Vector2d along = r > 1e-9 ? Eigen::Vector2d(ray / r) : Eigen::Vector2d::UnitY();
  const Eigen::Vector2d across(-along.y(), along.x());
  const double s_along = base_m + per_range2 * r * r;
  return s_along * s_along * along * along.transpose() + base_m * base_m * across * across.transpose();
}

std::vector<Measurement> measurements_of(const std::vector<Detection>& dets, const TrackFrame& frame,
                                         const MeasurementNoise& noise, double min_score, const DepthFrame* image) {
  const Eigen::Vector2d foot = frame.camera_to_track.translation.head<2>();
  std::vector<Measurement> out;
  for (size_t i = 0; i < dets.size(); ++i) {
    if (dets[i].score < min_score) continue;
    const Eigen::Vector2d p = frame.camera_to_track.apply(dets[i].center).head<2>();
    out.push_back({p, noise.covariance(p, foot), dets[i].score, static_cast<int>(i), {}});
    if (image) out.back().hue = hue_histogram(*image, dets[i].box, dets[i].center.z());
  }
  return out;
}

namespace {

// A track's floor point back in the camera frame, its centre center_height above the floor.
Detection predicted(const TrackReport& t, const TrackFrame& frame, double center_height) {
  const Pose to_camera = frame.camera_to_track.inverse();
  Detection d;
  d.center = to_camera.apply(Eigen::Vector3d(t.position.x(), t.position.y(), center_height));
  d.height = 2 * center_height;
  d.method = "track";
  return d;
}

}  // namespace

std::vector<Detection> detections_with_tracks(const std::vector<Detection>& dets, const std::vector<TrackReport>& tracks,
                                              const TrackFrame& frame) {
  std::vector<Detection> out = dets;
  const Eigen::Matrix3d to_camera = frame.camera_to_track.rotation.transpose();
  for (const TrackReport& t : tracks) {
    Detection* d = nullptr;
    if (t.measurement >= 0) {
      d = &out.at(static_cast<size_t>(t.measurement));
    } else {
      out.push_back(predicted(t, frame, 0.85));
      d = &out.back();
    }
    d->track_id = t.id;
    d->velocity = to_camera * Eigen::Vector3d(t.velocity.x(), t.velocity.y(), 0);
  }
  return out;
}

}  // namespace vkp::tracking
