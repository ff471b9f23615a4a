// Explicitly seeded random streams. Each purpose (clutter of one room, odometry of one robot,
// scan k of one robot) gets its own stream derived from (seed, names, index), so results do not
// depend on the order in which things are generated, and scans can be produced lazily.
// The normal deviate is our own Box-Muller so that files are identical across standard libraries.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string_view>

namespace sgraphs::sim {

// FNV-1a: a stable string hash (std::hash is not specified to be stable).
inline std::uint64_t stableHash(std::string_view text, std::uint64_t h = 1469598103934665603ULL) {
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

// splitmix64 finaliser: decorrelates nearby seeds.
inline std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

inline std::uint64_t streamSeed(std::uint64_t seed, std::string_view who, std::string_view purpose,
                                std::uint64_t index = 0) {
  std::uint64_t h = stableHash(who, mixSeed(seed));
  h = stableHash("/", h);
  h = stableHash(purpose, h);
  return mixSeed(h ^ mixSeed(index + 0x51ED27ULL));
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * M_PI * u2);
  }
  double normal(double sigma) { return sigma * normal(); }
  bool bernoulli(double p) { return uniform() < p; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace sgraphs::sim
