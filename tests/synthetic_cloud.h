// Small synthetic organized clouds for the reader tests: an exact pinhole projection with
// holes and colour, so that round trips and intrinsics recovery have a known answer.
#pragma once
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <vkpeople/frames.hpp>
#include <vkpeople/geometry.hpp>

namespace vkp::test {

// A tilted surface seen through camera k; every 7th point is a hole (NaN x y z).
inline OrganizedCloud synthetic_cloud(const Intrinsics& k, bool with_rgb) {
  OrganizedCloud c;
  c.width = k.width;
  c.height = k.height;
  const std::size_t n = static_cast<std::size_t>(k.width) * k.height;
  c.x.resize(n);
  c.y.resize(n);
  c.z.resize(n);
  if (with_rgb) c.rgb.resize(3 * n);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      const double z = 1.5 + 0.01 * u + 0.02 * v;
      const bool hole = i % 7 == 3;
      c.x[i] = hole ? nan : static_cast<float>((u - k.cx) * z / k.fx);
      c.y[i] = hole ? nan : static_cast<float>((v - k.cy) * z / k.fy);
      c.z[i] = hole ? nan : static_cast<float>(z);
      if (with_rgb) {
        c.rgb[3 * i] = static_cast<std::uint8_t>(u * 3);
        c.rgb[3 * i + 1] = static_cast<std::uint8_t>(v * 5);
        c.rgb[3 * i + 2] = static_cast<std::uint8_t>(u ^ v);
      }
    }
  return c;
}

inline Intrinsics small_camera() { return Intrinsics{52.5, 52.5, 31.5, 23.5, 64, 48}; }

inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace vkp::test
