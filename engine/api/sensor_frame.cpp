#include <utility>

#include <vkpeople/frames.hpp>

namespace vkp {

const char* to_string(Sensor sensor) {
  switch (sensor) {
    case Sensor::Depth: return "depth";
    case Sensor::Stereo: return "stereo";
    case Sensor::Thermal: return "thermal";
    case Sensor::Color: return "color";
  }
  return "?";
}

bool SensorFrame::has(Sensor sensor) const {
  switch (sensor) {
    case Sensor::Depth: return depth.has_value();
    case Sensor::Stereo: return stereo.has_value();
    case Sensor::Thermal: return thermal.has_value();
    case Sensor::Color: return color.has_value() || (depth && depth->has_rgb());
  }
  return false;
}

SensorFrame SensorFrame::from_depth(DepthFrame frame, double timestamp_s) {
  SensorFrame f;
  f.timestamp_s = timestamp_s;
  f.source = frame.source;
  if (frame.camera) f.camera.depth = PinholeCamera(*frame.camera);
  f.depth = std::move(frame);
  return f;
}

}  // namespace vkp
