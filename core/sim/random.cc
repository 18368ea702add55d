#include "core/sim/random.h"

#include <algorithm>

namespace rivage::sim {
namespace {

// One multiply-xorshift round over a linear mix of the coordinates: the noise's hot path,
// and well enough mixed for textures (each octave also has its own seed).
inline double Lattice3(uint64_t seed, int64_t x, int64_t y, int64_t z) {
  uint64_t h = seed + static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull +
               static_cast<uint64_t>(y) * 0xC2B2AE3D27D4EB4Full +
               static_cast<uint64_t>(z) * 0x165667B19E3779F9ull;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 29;
  return HashToUnit(h);
}

inline double Smooth(double t) { return t * t * (3.0 - 2.0 * t); }

}  // namespace

double ValueNoise3(uint64_t seed, double x, double y, double z) {
  const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
  const int64_t ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy),
                iz = static_cast<int64_t>(fz);
  const double tx = Smooth(x - fx), ty = Smooth(y - fy), tz = Smooth(z - fz);
  double c[2][2];
  for (int dz = 0; dz < 2; ++dz) {
    for (int dy = 0; dy < 2; ++dy) {
      const double a = Lattice3(seed, ix, iy + dy, iz + dz);
      const double b = Lattice3(seed, ix + 1, iy + dy, iz + dz);
      c[dz][dy] = a + (b - a) * tx;
    }
  }
  const double lo = c[0][0] + (c[0][1] - c[0][0]) * ty;
  const double hi = c[1][0] + (c[1][1] - c[1][0]) * ty;
  return lo + (hi - lo) * tz;
}

double ValueNoise2Gradient(uint64_t seed, double x, double y, double* gx, double* gy) {
  const double fx = std::floor(x), fy = std::floor(y);
  const int64_t ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  const double ux = x - fx, uy = y - fy;
  const double tx = Smooth(ux), ty = Smooth(uy);
  const double dtx = 6.0 * ux * (1.0 - ux), dty = 6.0 * uy * (1.0 - uy);
  const double a = Lattice3(seed, ix, iy, 0), b = Lattice3(seed, ix + 1, iy, 0);
  const double c = Lattice3(seed, ix, iy + 1, 0), d = Lattice3(seed, ix + 1, iy + 1, 0);
  *gx = dtx * ((b - a) + (a - b - c + d) * ty);
  *gy = dty * ((c - a) + (a - b - c + d) * tx);
  return a + (b - a) * tx + (c - a) * ty + (a - b - c + d) * tx * ty;
}

double ValueNoise2(uint64_t seed, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const int64_t ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  const double tx = Smooth(x - fx), ty = Smooth(y - fy);
  const double a = Lattice3(seed, ix, iy, 0), b = Lattice3(seed, ix + 1, iy, 0);
  const double c = Lattice3(seed, ix, iy + 1, 0), d = Lattice3(seed, ix + 1, iy + 1, 0);
  const double lo = a + (b - a) * tx, hi = c + (d - c) * tx;
  return lo + (hi - lo) * ty;
}

double Fbm3(uint64_t seed, double x, double y, double z, double base_wavelength, int octaves,
            double min_wavelength, double gain) {
  double sum = 0.0, norm = 0.0, amplitude = 1.0, wavelength = base_wavelength;
  for (int i = 0; i < octaves; ++i) {
    norm += amplitude;
    if (wavelength * 2.0 < min_wavelength) {
      sum += 0.5 * amplitude;  // below the pixel footprint: the octave's mean
    } else {
      const double f = 1.0 / wavelength;
      // Each octave has its own lattice and offset so octaves do not align.
      const double n = ValueNoise3(seed + 0x51ED27ull * (i + 1), x * f + 17.3 * i, y * f - 9.1 * i,
                                   z * f + 3.7 * i);
      // Fades in over one octave instead of popping as the camera approaches.
      const double w = std::min(1.0, (wavelength * 2.0 - min_wavelength) / wavelength);
      sum += (0.5 + w * (n - 0.5)) * amplitude;
    }
    amplitude *= gain;
    wavelength *= 0.5;
  }
  return sum / norm;
}

}  // namespace rivage::sim
