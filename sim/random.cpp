#include "sim/random.h"

#include <cmath>

namespace vkp::sim {

namespace {
// splitmix64's finaliser: neighbouring (seed, frame, stream) triples give unrelated seeds.
uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
}  // namespace

std::mt19937_64 make_rng(uint64_t seed, uint64_t frame, Stream stream) {
  return std::mt19937_64(mix(mix(mix(seed) ^ frame) ^ static_cast<uint64_t>(stream)));
}

double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

double uniform(std::mt19937_64& g, double lo, double hi) { return lo + (hi - lo) * uniform01(g); }

int uniform_int(std::mt19937_64& g, int lo, int hi) {
  return lo + static_cast<int>(uniform01(g) * static_cast<double>(hi - lo + 1));
}

bool chance(std::mt19937_64& g, double p) { return uniform01(g) < p; }

double gaussian(std::mt19937_64& g) {
  const double u1 = 1.0 - uniform01(g);  // (0, 1]: log stays finite
  const double u2 = uniform01(g);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace vkp::sim
