#pragma once

#include <cmath>
#include <cstdint>

namespace rivage::sim {

// Deterministic randomness of the simulator. The standard library's distributions are
// implementation-defined, so the simulator draws everything from these: the same seed gives
// the same bytes with any compiler or library.

inline uint64_t SplitMix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline uint64_t HashCombine(uint64_t a, uint64_t b) {
  return SplitMix64(a ^ (SplitMix64(b) + 0x632BE59BD9B4E019ull));
}

// A uniform double in [0, 1) from a hash.
inline double HashToUnit(uint64_t h) {
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

// A small seeded generator (SplitMix64 stream) with its own uniform and normal draws.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(SplitMix64(seed)) {}
  uint64_t Next() { return SplitMix64(state_ += 0x9E3779B97F4A7C15ull); }
  double Uniform() { return HashToUnit(Next()); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  int UniformInt(int lo, int hi) {
    return lo + static_cast<int>(Uniform() * (hi - lo + 1));
  }  // [lo, hi]
  bool Chance(double p) { return Uniform() < p; }
  // Standard normal by Box-Muller (one value per call; simple beats fast here).
  double Normal() {
    const double u1 = 1.0 - Uniform();  // (0, 1]
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  double Normal(double mean, double sigma) { return mean + sigma * Normal(); }

 private:
  uint64_t state_;
};

// Seeded value noise in [0, 1] on the integer lattice, smoothly interpolated.
double ValueNoise3(uint64_t seed, double x, double y, double z);
double ValueNoise2(uint64_t seed, double x, double y);
// ValueNoise2 and its gradient (d/dx, d/dy), in one evaluation.
double ValueNoise2Gradient(uint64_t seed, double x, double y, double* gx, double* gy);
// Fractal sum of value noise in [0, 1]. `base_wavelength` is the largest feature in metres;
// octaves halve it. Octaves shorter than `min_wavelength` (about two pixel footprints) are
// replaced by their mean, so distant surfaces do not alias into per-frame noise.
double Fbm3(uint64_t seed, double x, double y, double z, double base_wavelength, int octaves,
            double min_wavelength, double gain = 0.5);

}  // namespace rivage::sim
