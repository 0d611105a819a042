// What the sensors give, one type per kind, and SensorFrame, which holds whichever of them one
// time step of a sensor head has. Images are row-major and tightly packed (no row padding).
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <vkpeople/geometry.hpp>

namespace vkp {

// Width x height pixels.
struct ImageShape {
  int width = 0;
  int height = 0;
  size_t pixels() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  bool operator==(const ImageShape&) const = default;
};

// A depth frame as every depth detector sees it.
struct DepthFrame {
  int width = 0;
  int height = 0;
  std::vector<float> depth_m;     // metres along the optical axis (z), width*height; NaN or 0 = no reading
  std::vector<uint8_t> rgb;       // optional: 3 bytes per pixel (R, G, B) registered to the depth; empty if absent
  std::optional<Intrinsics> camera;  // the depth camera; detectors need it (from a camera file or recovered)
  std::string source;             // file the frame came from, for messages and outputs

  float at(int x, int y) const { return depth_m[static_cast<size_t>(y) * width + x]; }
  bool has_rgb() const { return !rgb.empty(); }
};

// An organized point cloud (PCD): x y z per pixel in the camera frame (metres), NaN = no reading.
struct OrganizedCloud {
  int width = 0;
  int height = 0;
  std::vector<float> x, y, z;     // width*height each
  std::vector<uint8_t> rgb;       // optional, 3 bytes per point
  std::string source;
};

// An 8-bit image: a grey level (stereo views, LLVIP-style infrared) or a mask (nonzero = set).
struct GrayImage {
  ImageShape shape;
  std::vector<uint8_t> pixels;  // shape.pixels() bytes
  uint8_t at(int x, int y) const { return pixels[static_cast<size_t>(y) * shape.width + x]; }
};

// Both views of a rectified stereo pair, the same size; the rig is the frame's CameraSetup::stereo.
struct StereoPair {
  GrayImage left;
  GrayImage right;
};

// Disparity maps store round(kDisparityScale * d) as uint16, 0 = no match: the same numbers as
// DESIGN.md's disparity PNG, so a map goes to a file without conversion.
constexpr int kDisparityScale = 16;

// A disparity map of the left view: round(16 d) per pixel, d in pixels; 0 = no match.
struct DisparityMap {
  ImageShape shape;
  std::vector<uint16_t> values;
  uint16_t at(int x, int y) const { return values[static_cast<size_t>(y) * shape.width + x]; }
};

// A thermal image: raw 16-bit values and, for a radiometric camera, their scale to kelvin.
struct ThermalImage {
  ImageShape shape;
  std::vector<uint16_t> values;  // shape.pixels() values
  // kelvin = values * kelvin_per_unit; 0 (default) = not radiometric (relative intensity only).
  // The simulator's thermal frames are kelvin x 100: 0.01 (io.hpp's kSimulatorKelvinPerUnit).
  double kelvin_per_unit = 0;
  bool radiometric() const { return kelvin_per_unit > 0; }
};

// A colour image, 3 bytes per pixel (R, G, B).
struct ColorImage {
  ImageShape shape;
  std::vector<uint8_t> rgb;  // 3 * shape.pixels() bytes
};

// The kinds of data a detector can need.
enum class Sensor { Depth, Stereo, Thermal, Color };
const char* to_string(Sensor sensor);  // "depth", "stereo", "thermal", "color"

// One time step of a sensor head: whichever images it has, with its camera setup.
struct SensorFrame {
  double timestamp_s = 0;               // seconds, on the clock of the stream (monotonic within a stream)
  std::optional<DepthFrame> depth;      // carries its own depth-camera intrinsics
  std::optional<StereoPair> stereo;
  std::optional<ThermalImage> thermal;
  std::optional<ColorImage> color;
  CameraSetup camera;                   // the stereo rig and thermal camera, where the frame has them
  std::string source;                   // where the frame came from, for messages and outputs

  bool has(Sensor sensor) const;
  // A SensorFrame holding only `frame` (camera.depth from its intrinsics when present).
  static SensorFrame from_depth(DepthFrame frame, double timestamp_s = 0);
};

}  // namespace vkp
