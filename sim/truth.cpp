#include "sim/truth.h"

#include <map>
#include <vector>

#include "engine/core/error.h"

namespace vkp::sim {

FrameDetections frame_truth(const Scene& scene, const GBuffer& g, const std::vector<float>& measured,
                            const View& view, int frame, const std::string& source) {
  require(measured.size() == g.prim.size(), "frame_truth measured: " + std::to_string(measured.size()) +
                                                " depths for " + std::to_string(g.prim.size()) + " pixels");
  std::vector<int> visible(scene.people.size(), 0);
  for (size_t i = 0; i < g.prim.size(); ++i) {
    const int p = g.prim[i];
    if (p >= 0 && scene.prims[p].owner >= 0 && measured[i] > 0) ++visible[scene.prims[p].owner];
  }
  FrameDetections out;
  out.frame = frame;
  out.source = source;
  const Pose to_camera = view.camera_to_world.inverse();
  for (size_t k = 0; k < scene.people.size(); ++k) {
    const PersonInstance& person = scene.people[k];
    const Coverage c = coverage_alone(scene, view, person.first_prim, person.end_prim);
    if (c.pixels == 0) continue;
    Detection d;
    d.center = to_camera.apply((person.extent.lo + person.extent.hi) / 2);
    d.height = person.height;
    d.box = {static_cast<double>(c.u0), static_cast<double>(c.v0), static_cast<double>(c.u1 - c.u0 + 1),
             static_cast<double>(c.v1 - c.v0 + 1)};
    d.score = 1;
    d.method = "truth";
    d.id = person.id;
    d.visible = static_cast<double>(visible[k]) / c.pixels;
    d.pose = person.pose;
    d.facing_deg = person.facing_deg;
    out.detections.push_back(d);
  }
  return out;
}

cv::Mat person_labels(const Scene& scene, const GBuffer& g) {
  cv::Mat labels(g.height, g.width, CV_16UC1, cv::Scalar(0));
  for (int v = 0; v < g.height; ++v) {
    auto* row = labels.ptr<uint16_t>(v);
    for (int u = 0; u < g.width; ++u) {
      const int p = g.prim[g.index(u, v)];
      if (p >= 0 && scene.prims[p].owner >= 0) row[u] = static_cast<uint16_t>(scene.people[scene.prims[p].owner].id + 1);
    }
  }
  return labels;
}

DetectionsFile world_truth(const std::vector<std::vector<FrameDetections>>& per_camera,
                           const std::vector<Pose>& camera_to_world) {
  require(!per_camera.empty() && per_camera.size() == camera_to_world.size(),
          "world_truth: " + std::to_string(per_camera.size()) + " cameras' truth for " +
              std::to_string(camera_to_world.size()) + " poses");
  DetectionsFile out;
  out.ground_plane = FloorPlane{{0, 0, 1, 0}};
  out.backend = "simulate";
  for (size_t i = 0; i < per_camera[0].size(); ++i) {
    std::map<int, Detection> people;  // by id
    for (size_t k = 0; k < per_camera.size(); ++k) {
      const FrameDetections& f = per_camera[k].at(i);
      require(f.frame == per_camera[0][i].frame, "world_truth: the cameras' truth frames differ");
      for (Detection d : f.detections) {
        d.center = camera_to_world[k].apply(d.center);
        d.box = {};
        const auto seen = people.find(*d.id);
        if (seen == people.end() || *d.visible > *seen->second.visible) people[*d.id] = d;
      }
    }
    FrameDetections w;
    w.frame = per_camera[0][i].frame;
    w.source = per_camera[0][i].source;
    w.time_s = per_camera[0][i].time_s;
    for (auto& [id, d] : people) w.detections.push_back(d);
    out.frames.push_back(std::move(w));
  }
  return out;
}

}  // namespace vkp::sim
