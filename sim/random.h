// Every random draw of the simulator comes from a generator seeded by (seed, frame, stream), so a
// frame's content depends neither on the frames before it nor on which thread renders it, and the
// same seed gives the same bytes. Uniforms and Gaussians are computed here rather than with
// <random>'s distributions, whose algorithms differ between standard libraries.
#pragma once
#include <cstdint>
#include <random>

namespace vkp::sim {

enum class Stream : uint64_t {
  kScene = 1,       // furniture layout, materials
  kRig,             // camera height, tilt, position
  kPeople,          // bodies and their plans
  kDepthNoise,
  kColorNoise,
  kLeftNoise,
  kRightNoise,
  kThermalNoise,
  kThermalPattern,  // the thermal sensor's fixed column pattern
  kAir,             // the room air temperature
  kMargin,          // the Kinect's registration borders
  kObjects,         // the negatives scattered per seed (partitions, robots, screens, ...)
  kPath,            // a moving sensor head's path
  kMounts,          // where the cameras of a multi-camera scenario hang
  kBoard,           // a calibration board's poses
  kBoardNoise,      // how the stereo pair and the thermal camera locate its markers
};

// Frame index for draws that belong to the whole run rather than one frame.
inline constexpr uint64_t kWholeRun = ~uint64_t{0};

std::mt19937_64 make_rng(uint64_t seed, uint64_t frame, Stream stream);

double uniform01(std::mt19937_64& g);  // [0, 1), 53 bits
double uniform(std::mt19937_64& g, double lo, double hi);
int uniform_int(std::mt19937_64& g, int lo, int hi);  // inclusive
bool chance(std::mt19937_64& g, double p);
double gaussian(std::mt19937_64& g);  // zero mean, unit variance (Box-Muller)

}  // namespace vkp::sim
