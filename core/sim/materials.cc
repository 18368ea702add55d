#include "core/sim/materials.h"

#include <algorithm>
#include <cmath>

#include "core/sim/random.h"

namespace rivage::sim {
namespace {

using Vec3 = Eigen::Vector3d;

double SmoothStep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

Vec3 Mix(const Vec3& a, const Vec3& b, double t) { return a + (b - a) * t; }

double Frac(double x) { return x - std::floor(x); }

double Hash2(uint64_t seed, int64_t a, int64_t b) {
  return HashToUnit(
      HashCombine(seed, static_cast<uint64_t>(a) * 0x9E3779B1ull + static_cast<uint64_t>(b)));
}

// A sharp-edged pattern in [0, 1] (patches where seeded noise exceeds `threshold`): edges
// and corners are what feature detectors find, so surfaces are built from layers of these.
// Below the pixel footprint the layer fades to its mean coverage instead of aliasing.
double Blotch(uint64_t seed, const Vec3& p, double wavelength, double min_wavelength,
              double threshold) {
  const double mean = 1.0 - threshold;
  if (wavelength < min_wavelength) return mean;
  const double f = 1.0 / wavelength;
  const double n = ValueNoise3(seed, p.x() * f, p.y() * f, p.z() * f);
  const double edge = 0.03 + 0.5 * min_wavelength / wavelength;  // softer as it nears a pixel
  const double v = SmoothStep(threshold - edge, threshold + edge, n);
  const double fade = std::min(1.0, (wavelength - min_wavelength) / min_wavelength);
  return mean + fade * (v - mean);
}

double Layer(double v, double lo, double hi) { return lo + (hi - lo) * v; }

}  // namespace

Shader::Shader(const World& world, const Appearance& appearance, bool shadows,
               double shadow_distance)
    : world_(world),
      app_(appearance),
      shadows_(shadows),
      shadow_distance_(shadow_distance),
      seed_(HashCombine(world.seed(), 0x7E47)) {}

double Shader::Exposure() const {
  const double sun = app_.sun_colour.mean() * std::max(0.15, app_.sun_direction.z());
  return 0.62 / (0.55 * sun + 0.45 * app_.ambient.mean());
}

Vec3 Shader::Albedo(const Hit& hit, double footprint) const {
  const Vec3& p = hit.point;
  const double minw = 2.0 * footprint;
  const Primitive* prim = hit.primitive >= 0 ? &world_.primitives()[hit.primitive] : nullptr;
  const double tint = prim ? prim->tint : 0.0;
  switch (hit.material) {
    case Material::kTerrain: {
      const World::TerrainSample s = world_.TerrainAt(p.x(), p.y());
      const double grain = Fbm3(seed_ + 1, p.x(), p.y(), p.z(), 2.0, 8, minw);
      const double fine = Fbm3(seed_ + 2, p.x(), p.y(), p.z(), 0.12, 4, minw);
      // Grass: the season's colour, in patches, tufts and blades.
      const Vec3 flat(p.x(), p.y(), 0.0);
      Vec3 grass = app_.grass * (0.6 + 0.8 * grain) *
                   Layer(Blotch(seed_ + 4, flat, 0.3, minw, 0.52), 0.82, 1.12) *
                   Layer(Blotch(seed_ + 5, flat, 0.07, minw, 0.5), 0.72, 1.18) *
                   Layer(Blotch(seed_ + 6, flat, 0.025, minw, 0.5), 0.85, 1.1);
      const double dry = SmoothStep(0.55, 0.75, Fbm3(seed_ + 3, p.x(), p.y(), 0, 9.0, 3, minw));
      grass = Mix(grass, Vec3(0.33, 0.29, 0.15) * (0.7 + 0.6 * fine), 0.5 * dry);
      const Vec3 sand = Vec3(0.52, 0.46, 0.35) * (0.8 + 0.4 * grain) * (0.85 + 0.3 * fine);
      const Vec3 gravel = Vec3(0.45, 0.42, 0.37) * (0.7 + 0.6 * fine) * (0.85 + 0.3 * grain);
      const Vec3 mud = Vec3(0.22, 0.19, 0.14) * (0.7 + 0.6 * grain) * (0.85 + 0.3 * fine);
      Vec3 c = Mix(grass, sand, s.beach);
      c = Mix(c, gravel, SmoothStep(0.3, 0.7, s.path));
      // Wet mud along the water line (it follows the water level through the year).
      const double above_water = p.z() - app_.water_level_z;
      c = Mix(c, mud, (1.0 - SmoothStep(0.05, 0.35, above_water)) * (1.0 - 0.6 * s.beach));
      return c;
    }
    case Material::kBark:
    case Material::kBirchBark: {
      // Furrows run along the trunk: stretch the noise vertically.
      const double furrow = Fbm3(seed_ + 10, p.x() * 1.0, p.y() * 1.0, p.z() * 0.18, 0.35, 6, minw);
      const double blotch = Fbm3(seed_ + 11, p.x(), p.y(), p.z(), 1.2, 3, minw);
      if (hit.material == Material::kBirchBark) {
        const double band = ValueNoise3(seed_ + 12, p.x() * 3.0, p.y() * 3.0, p.z() * 7.0);
        const double dark = SmoothStep(0.62, 0.7, band);
        return Mix(Vec3(0.72, 0.71, 0.66) * (0.85 + 0.3 * blotch), Vec3(0.08, 0.07, 0.06), dark);
      }
      const Vec3 stretched(p.x() * 2.5, p.y() * 2.5, p.z() * 0.4);  // furrows along the trunk
      Vec3 c = Vec3(0.25, 0.2, 0.15) * (0.75 + 0.5 * tint) * (0.6 + 0.6 * furrow) *
               (0.8 + 0.4 * blotch) *
               Layer(Blotch(seed_ + 13, stretched, 0.15, minw * 2.5, 0.5), 0.4, 1.2);
      c = Mix(c, Vec3(0.5, 0.5, 0.42), 0.7 * Blotch(seed_ + 14, p, 0.25, minw, 0.68));  // lichen
      // Moss towards the foot of the trunk.
      const double moss = (1.0 - SmoothStep(0.0, 1.8, p.z() + 0.6)) * SmoothStep(0.45, 0.6, blotch);
      return Mix(c, Vec3(0.14, 0.2, 0.06) * (0.6 + 0.8 * furrow), moss);
    }
    case Material::kLeaves:
    case Material::kShrub: {
      const double u = prim ? prim->u : 0.0;
      Vec3 base =
          app_.leaves.cwiseProduct(Vec3(0.85 + 0.3 * tint, 0.9 + 0.2 * (1 - tint), 0.8 + 0.4 * u));
      if (hit.material == Material::kShrub) base = base.cwiseProduct(Vec3(0.85, 0.95, 0.8));
      // Autumn: each tree turns to its own colour, some earlier than others.
      const Vec3 autumn = tint < 0.33   ? Vec3(0.62, 0.46, 0.08)
                          : tint < 0.66 ? Vec3(0.62, 0.26, 0.05)
                                        : Vec3(0.46, 0.1, 0.05);
      base = Mix(base, autumn, std::clamp(app_.autumn * (0.55 + 0.6 * u), 0.0, 1.0));
      // Clumps of leaves (~40 cm) with dark gaps between them, single leaves, leaf veins.
      const double low = Fbm3(seed_ + 20, p.x(), p.y(), p.z(), 1.2, 2, minw);
      Vec3 c = base * (0.7 + 0.6 * low) * Layer(Blotch(seed_ + 23, p, 0.4, minw, 0.5), 0.25, 1.15) *
               Layer(Blotch(seed_ + 24, p, 0.11, minw, 0.48), 0.45, 1.25) *
               Layer(Blotch(seed_ + 25, p, 0.04, minw, 0.5), 0.75, 1.15);
      if (prim && prim->flowering && app_.blossom > 0.05) {
        const double bloom = ValueNoise3(seed_ + 22, p.x() * 7.0, p.y() * 7.0, p.z() * 7.0);
        const double amount =
            SmoothStep(1.0 - 0.45 * app_.blossom, 1.05 - 0.45 * app_.blossom, bloom);
        c = Mix(c, tint < 0.5 ? Vec3(0.85, 0.85, 0.8) : Vec3(0.85, 0.55, 0.65), amount);
      }
      return c;
    }
    case Material::kNeedles: {
      const double n = Fbm3(seed_ + 30, p.x(), p.y(), p.z(), 1.0, 2, minw);
      return Vec3(0.06, 0.14, 0.07) * (0.75 + 0.5 * tint) * (0.7 + 0.6 * n) *
             Layer(Blotch(seed_ + 31, p, 0.3, minw, 0.5), 0.3, 1.2) *
             Layer(Blotch(seed_ + 32, p, 0.07, minw, 0.5), 0.5, 1.3);
    }
    case Material::kReeds: {
      const double stripes =
          Fbm3(seed_ + 40, p.x() * 4.0, p.y() * 4.0, p.z() * 0.25, 0.4, 5, minw * 4.0);
      const Vec3 green(0.22, 0.33, 0.1), straw(0.5, 0.42, 0.24);
      const double dry = std::clamp(1.0 - app_.foliage + 0.35 * app_.autumn, 0.0, 1.0);
      return Mix(green, straw, dry) * (0.45 + 1.0 * stripes) * (0.8 + 0.4 * tint);
    }
    case Material::kStone: {
      const double n = Fbm3(seed_ + 50, p.x(), p.y(), p.z(), 0.6, 8, minw);
      const double lichen = Blotch(seed_ + 51, p, 0.18, minw, 0.66);
      Vec3 c = Vec3(0.4, 0.39, 0.37) * (0.75 + 0.5 * tint) * (0.6 + 0.8 * n) *
               Layer(Blotch(seed_ + 52, p, 0.25, minw, 0.55), 0.55, 1.2) *
               Layer(Blotch(seed_ + 53, p, 0.06, minw, 0.5), 0.75, 1.15);
      c = Mix(c, Vec3(0.55, 0.55, 0.32), 0.7 * lichen);
      // Wet and dark just above the water.
      return c * (0.55 + 0.45 * SmoothStep(0.0, 0.25, p.z() - app_.water_level_z));
    }
    case Material::kBrick: {
      const Primitive& b = *prim;
      const Vec3 local = hit.local;
      const bool side_x = std::abs(std::abs(local.x()) - b.b.x()) < 1e-6;  // on an x face
      const double u = side_x ? local.y() : local.x();
      const double v = local.z() + b.b.z();  // height above the wall's foot
      const double half = side_x ? b.b.y() : b.b.x();
      // Windows on a 3 m grid, one row per storey.
      const double fu = Frac((u + half) / 3.0) * 3.0, fv = Frac(v / 3.0) * 3.0;
      if (v > 1.2 && v < 2.0 * b.b.z() - 0.8 && fu > 0.9 && fu < 2.1 && fv > 0.9 && fv < 2.3 &&
          std::abs(u) < half - 0.8) {
        const bool frame =
            fu < 0.98 || fu > 2.02 || fv < 0.98 || fv > 2.22 || std::abs(fu - 1.5) < 0.035;
        if (frame) return Vec3(0.8, 0.8, 0.78);
        const double curtain =
            Hash2(seed_ + 60, static_cast<int64_t>(std::floor((u + half) / 3.0)),
                  static_cast<int64_t>(std::floor(v / 3.0)) * 7 + (side_x ? 1 : 0));
        return Vec3(0.05, 0.06, 0.08) * (0.7 + 0.6 * curtain) +
               (curtain > 0.7 ? Vec3(0.3, 0.25, 0.18) : Vec3::Zero());
      }
      const double stain = Fbm3(seed_ + 61, p.x(), p.y(), p.z(), 2.0, 4, minw);
      if (b.tint > 0.6) return Vec3(0.72, 0.68, 0.6) * (0.8 + 0.35 * stain);  // plastered
      Vec3 brick = Vec3(0.48, 0.22, 0.14) * (0.8 + 0.35 * stain);
      if (minw < 0.07) {
        const double row = std::floor(v / 0.075);
        const double offset = std::fmod(row, 2.0) * 0.115;
        const double col = std::floor((u + offset) / 0.23);
        const bool mortar = Frac(v / 0.075) < 0.14 || Frac((u + offset) / 0.23) < 0.05;
        if (mortar) return Vec3(0.55, 0.53, 0.5) * (0.85 + 0.3 * stain);
        brick *=
            0.75 + 0.5 * Hash2(seed_ + 62, static_cast<int64_t>(row), static_cast<int64_t>(col));
      }
      return brick;
    }
    case Material::kRoof: {
      const double rows = Frac(p.z() * 3.3 + p.x() * 0.01);
      const double n = Fbm3(seed_ + 70, p.x(), p.y(), p.z(), 1.0, 5, minw);
      const Vec3 c = tint < 0.5 ? Vec3(0.3, 0.14, 0.1) : Vec3(0.2, 0.21, 0.23);
      return c * (0.7 + 0.5 * n) * (minw < 0.1 && rows < 0.15 ? 0.6 : 1.0);
    }
    case Material::kWood: {
      const double grain =
          Fbm3(seed_ + 80, p.x() * 4.0, p.y() * 4.0, p.z() * 0.5, 0.5, 5, minw * 4.0);
      return Vec3(0.4, 0.27, 0.15) * (0.6 + 0.7 * grain);
    }
    case Material::kHull: {
      const double n = Fbm3(seed_ + 90, p.x(), p.y(), p.z(), 0.8, 4, minw);
      const Vec3 paint = tint < 0.5 ? Vec3(0.75, 0.75, 0.72) : Vec3(0.1, 0.2, 0.45);
      const bool stripe = std::abs(hit.local.z() - 0.12) < 0.05;
      return (stripe ? Vec3(0.55, 0.08, 0.06) : paint) * (0.85 + 0.3 * n);
    }
  }
  return Vec3(0.5, 0.5, 0.5);
}

Vec3 Shader::Surface(const Hit& hit, const Vec3& dir, double footprint, bool cast_shadows) const {
  const Vec3 albedo = Albedo(hit, footprint);
  Vec3 n = hit.normal;
  const bool foliage = hit.material == Material::kLeaves || hit.material == Material::kShrub ||
                       hit.material == Material::kNeedles || hit.material == Material::kReeds;
  if (n.dot(dir) > 0) n = -n;  // two-sided (canopies seen from inside, caps)
  const Vec3& sun = app_.sun_direction;
  double direct = 0.0;
  if (sun.z() > 0.0) {
    double lambert = n.dot(sun);
    if (foliage) lambert = 0.35 + 0.65 * std::max(0.0, lambert);  // light goes through leaves
    if (lambert > 0) {
      const bool lit = !(cast_shadows && shadows_) ||
                       !world_.Occluded(hit.point + n * 0.03, sun, shadow_distance_, app_);
      direct = lit ? lambert : 0.0;
    }
  }
  // Sky light: more from above; canopies are darker inside.
  const double sky = 0.55 + 0.45 * std::max(-0.3, n.z());
  const double occlusion = foliage ? 0.75 : 1.0;
  const Vec3 light = app_.sun_colour * direct + app_.ambient * sky * occlusion;
  return albedo.cwiseProduct(light);
}

Vec3 Shader::Sky(const Vec3& dir) const {
  const double e = std::max(0.0, dir.z());
  Vec3 c = Mix(app_.sky_horizon, app_.sky_zenith, std::pow(e, 0.55));
  const double clear = 1.0 - app_.overcast;
  const double cos_sun = dir.dot(app_.sun_direction);
  if (app_.sun_direction.z() > -0.05) {
    c += Vec3(1.0, 0.9, 0.75) * (0.35 * clear * std::pow(std::max(0.0, cos_sun), 12.0));
    if (cos_sun > 0.99985) c += Vec3(8, 7.5, 6.5) * clear;
  }
  if (e > 0.005) {
    const double s = 1.0 / (e + 0.06);
    const double cx = dir.x() * s * 2.0 + 37.0, cy = dir.y() * s * 2.0 - 11.0;
    const double n = Fbm3(app_.weather_seed, cx, cy, 0.0, 1.6, 5, 0.0);
    const double cover =
        SmoothStep(1.0 - app_.cloud_cover - 0.12, 1.0 - app_.cloud_cover + 0.18, n);
    const Vec3 cloud =
        Mix(Vec3(0.95, 0.95, 0.96), Vec3(0.62, 0.64, 0.68), 0.4 + 0.6 * app_.overcast) *
        (0.85 + 0.3 * Fbm3(app_.weather_seed + 1, cx * 3, cy * 3, 0, 0.5, 3, 0.0));
    c = Mix(c, cloud, cover * SmoothStep(0.0, 0.06, e));
  }
  return c * 1.25;
}

Vec3 Shader::Haze(const Vec3& colour, double distance) const {
  return Mix(colour, app_.sky_horizon * 1.1, 1.0 - std::exp(-distance / 900.0));
}

Vec3 Shader::Water(const World& world, const Vec3& point, const Vec3& dir, double time_s,
                   double footprint, bool trace, const Vec3* reuse, Vec3* reflected_out) const {
  // Ripples: two scales of drifting value noise; their slopes tilt the mirror.
  const uint64_t s = app_.weather_seed + 5;
  const double wind = 0.4 + 0.8 * app_.overcast;
  // Slope of the surface: analytic gradients of the two noise layers.
  const double amp = 0.12 * wind;
  double ax, ay, gx, gy;
  ValueNoise2Gradient(s, point.x() / 2.1 + 0.21 * time_s, point.y() / 1.3, &ax, &ay);
  gx = 0.6 * amp * ax / 2.1;
  gy = 0.6 * amp * ay / 1.3;
  if (footprint < 0.12) {
    ValueNoise2Gradient(s + 1, point.x() / 0.55 - 0.13 * time_s, point.y() / 0.7 + 0.3 * time_s,
                        &ax, &ay);
    gx += 0.25 * amp * ax / 0.55;
    gy += 0.25 * amp * ay / 0.7;
  }
  const Vec3 n = Vec3(-gx, -gy, 1.0).normalized();
  Vec3 r = dir - 2.0 * dir.dot(n) * n;
  if (r.z() < 0.002) r.z() = 0.002;
  r.normalize();
  const double cos_i = std::clamp(-dir.dot(n), 0.0, 1.0);
  const double fresnel = 0.02 + 0.98 * std::pow(1.0 - cos_i, 5.0);
  Vec3 reflected;
  Hit hit;
  if (trace) {
    reflected = world.Intersect(point + r * 0.01, r, 1e-3, 250.0, app_, &hit)
                    ? Haze(Surface(hit, r, 3.0 * footprint + 0.002 * hit.t, false), hit.t)
                    : Sky(r);
  } else {
    reflected = reuse ? *reuse : Sky(r);
  }
  if (reflected_out) *reflected_out = reflected;
  const Vec3 body = Vec3(0.045, 0.06, 0.05) * app_.ambient.mean() * 2.0;
  Vec3 c = Mix(body, reflected, std::clamp(0.08 + 0.85 * fresnel, 0.0, 1.0));
  const double clear = 1.0 - app_.overcast;
  if (app_.sun_direction.z() > 0) {
    const double spec = std::max(0.0, r.dot(app_.sun_direction));
    c += app_.sun_colour * clear * (30.0 * std::pow(spec, 600.0) + 0.25 * std::pow(spec, 30.0));
  }
  return c;
}

}  // namespace rivage::sim
