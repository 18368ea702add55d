#include "core/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "core/sim/random.h"
#include "core/sim/world_authoring.h"
#include "core/util/error.h"

namespace rivage::sim {
namespace {

constexpr double kBankFoot = kMeanWater - 0.45;  // terrain height at the shore line (d = 0)

double SmoothStep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

void WorldOptions::Check() const {
  RIVAGE_CHECK(extra_changes >= 0 && extra_changes <= World::kMaxExtraChanges,
               "WorldOptions.extra_changes must be in [0, 100]");
  RIVAGE_CHECK(static_cast<int>(change_days.size()) <= World::kNumChanges + extra_changes,
               "WorldOptions.change_days: more days than changes (6 + extra_changes)");
  RIVAGE_CHECK(path_offset >= 3 && path_offset <= 30,
               "WorldOptions.path_offset must be in [3, 30] m");
}

Eigen::Vector2d Loop::At(double s) const {
  s = std::fmod(s, length);
  if (s < 0) s += length;
  const double f = s / 0.5;
  const size_t i = static_cast<size_t>(f) % points.size();
  const size_t j = (i + 1) % points.size();
  const double w = f - std::floor(f);
  return points[i] * (1 - w) + points[j] * w;
}

Eigen::Vector2d Loop::TangentAt(double s) const { return (At(s + 1.0) - At(s - 1.0)).normalized(); }

double World::ShoreCurve::Radius(double angle) const {
  const double c = std::cos(angle), s = std::sin(angle);
  double r = a * b / std::sqrt(b * b * c * c + a * a * s * s);
  for (int k = 0; k < 6; ++k) r += harmonic_amp[k] * std::sin((k + 2) * angle + harmonic_phase[k]);
  return r;
}

double World::ShoreCurve::Outside(double x, double y) const {
  const double dx = x - centre.x(), dy = y - centre.y();
  const double rho = std::hypot(dx, dy);
  const double angle = std::atan2(dy, dx);
  const double r = Radius(angle);
  const double h = 1e-3;
  const double dr = (Radius(angle + h) - Radius(angle - h)) / (2 * h);
  return (rho - r) * r / std::sqrt(r * r + dr * dr);
}

World::World(const WorldOptions& options) : options_(options) {
  options_.Check();
  BuildShores();
  BuildLoops();
  BuildTerrain();
  PlaceStructures();
  PlaceChanges();
  PlaceVegetation();
  BuildGrid();
}

void World::BuildShores() {
  Rng rng(HashCombine(options_.seed, 1));
  lake_centre_ = {52.7, 40.1};  // the real lake's centre in the Symphony local frame
  main_shore_.centre = lake_centre_;
  main_shore_.a = rng.Uniform(190, 210);
  main_shore_.b = rng.Uniform(95, 105);
  for (int k = 0; k < 6; ++k) {
    main_shore_.harmonic_amp[k] = rng.Uniform(1.0, 5.0) / std::sqrt(k + 1.0);
    main_shore_.harmonic_phase[k] = rng.Uniform(0, 2 * M_PI);
  }
  island_shore_.centre = lake_centre_ + Eigen::Vector2d(rng.Uniform(-60, -30), rng.Uniform(-8, 8));
  island_shore_.a = rng.Uniform(38, 44);
  island_shore_.b = rng.Uniform(30, 36);
  for (int k = 0; k < 6; ++k) {
    island_shore_.harmonic_amp[k] = rng.Uniform(0.5, 3.0) / (k + 1.0);
    island_shore_.harmonic_phase[k] = rng.Uniform(0, 2 * M_PI);
  }
}

Loop World::MakeLoop(const ShoreCurve& curve, bool main) const {
  // Offset the shore by path_offset along its normal, then resample by arc length.
  constexpr int kSamples = 6000;
  std::vector<Eigen::Vector2d> raw(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    const double angle = 2 * M_PI * i / kSamples;
    const double h = 1e-3;
    auto shore = [&](double a) {
      return Eigen::Vector2d(curve.centre +
                             curve.Radius(a) * Eigen::Vector2d(std::cos(a), std::sin(a)));
    };
    const Eigen::Vector2d p = shore(angle);
    const Eigen::Vector2d tangent = (shore(angle + h) - shore(angle - h)).normalized();
    const Eigen::Vector2d outward(tangent.y(), -tangent.x());  // counter-clockwise curve
    raw[i] = p + (main ? -1.0 : 1.0) * options_.path_offset * outward;
  }
  Loop loop;
  loop.shore_on_right = main;
  loop.points.push_back(raw[0]);
  double carry = 0.0;
  for (int i = 1; i <= kSamples; ++i) {
    const Eigen::Vector2d a = raw[i - 1], b = raw[i % kSamples];
    const double seg = (b - a).norm();
    double pos = 0.5 - carry;
    while (pos <= seg) {
      loop.points.push_back(a + (b - a) * (pos / seg));
      pos += 0.5;
    }
    carry = seg - (pos - 0.5);
  }
  loop.points.pop_back();  // the last sample would duplicate the first
  loop.length = 0.5 * loop.points.size();
  return loop;
}

void World::BuildLoops() {
  main_loop_ = MakeLoop(main_shore_, true);
  island_loop_ = MakeLoop(island_shore_, false);
  // The tiny preset's stretch: the north shore, a little west of the lake's centre.
  double best = 1e18;
  for (size_t i = 0; i < main_loop_.points.size(); ++i) {
    const Eigen::Vector2d rel = main_loop_.points[i] - lake_centre_;
    const double score = std::abs(std::atan2(rel.y(), rel.x()) - 1.35);
    if (score < best) {
      best = score;
      tiny_start_ = 0.5 * i;
    }
  }
}

double World::LandDistance(double x, double y) const {
  return std::max(main_shore_.Outside(x, y), -island_shore_.Outside(x, y));
}

// Height and ground cover of the banks, from the two shore distances computed once.
double World::TerrainAll(double x, double y, double* land, double* beach, bool* path) const {
  const double d_main = main_shore_.Outside(x, y), d_island = -island_shore_.Outside(x, y);
  const double d = std::max(d_main, d_island);
  const double angle = std::atan2(y - lake_centre_.y(), x - lake_centre_.x());
  const double bn = ValueNoise2(HashCombine(options_.seed, 21), angle * 7.0 + 10.0, 0.5);
  const double b = d_main > d_island ? SmoothStep(0.68, 0.78, bn) : 0.0;
  const double path_centre =
      9.0 + 3.0 * (ValueNoise2(HashCombine(options_.seed, 22), angle * 12.0, 0.5) - 0.5);
  const bool on_path = std::abs(d_main - path_centre) < 0.9;
  if (land) *land = d;
  if (beach) *beach = b;
  if (path) *path = on_path;
  if (d < 0) return kBankFoot - std::min(2.0, -d * 0.2);
  const double bank = 2.3 * SmoothStep(0.0, 3.5 + 8.0 * b, d) + 1.2 * SmoothStep(6.0, 45.0, d);
  const double rolling = 1.2 *
                         (ValueNoise2(HashCombine(options_.seed, 23), x / 23.0, y / 23.0) - 0.5) *
                         SmoothStep(4.0, 16.0, d);
  return kBankFoot + bank + rolling + (on_path ? -0.05 : 0.0);
}

double World::BeachAmount(double x, double y) const {
  double beach;
  TerrainAll(x, y, nullptr, &beach, nullptr);
  return beach;
}

bool World::OnPath(double x, double y) const {
  bool path;
  TerrainAll(x, y, nullptr, nullptr, &path);
  return path;
}

double World::TerrainHeight(double x, double y) const {
  return TerrainAll(x, y, nullptr, nullptr, nullptr);
}

void World::BuildTerrain() {
  const double margin = 75.0;
  grid_min_ =
      lake_centre_ - Eigen::Vector2d(main_shore_.a + 15 + margin, main_shore_.b + 15 + margin);
  const Eigen::Vector2d extent =
      2.0 * Eigen::Vector2d(main_shore_.a + 15 + margin, main_shore_.b + 15 + margin);
  bx_ = static_cast<int>(std::ceil(extent.x() / (kCell * kBlock)));
  by_ = static_cast<int>(std::ceil(extent.y() / (kCell * kBlock)));
  nx_ = bx_ * kBlock;
  ny_ = by_ * kBlock;
  const size_t corners = static_cast<size_t>(nx_ + 1) * (ny_ + 1);
  heights_.resize(corners);
  land_distance_.resize(corners);
  beach_.resize(corners);
  path_.resize(corners);
  for (int j = 0; j <= ny_; ++j)
    for (int i = 0; i <= nx_; ++i) {
      const double x = grid_min_.x() + i * kCell, y = grid_min_.y() + j * kCell;
      const size_t k = static_cast<size_t>(j) * (nx_ + 1) + i;
      double land, beach;
      bool path;
      heights_[k] = static_cast<float>(TerrainAll(x, y, &land, &beach, &path));
      land_distance_[k] = static_cast<float>(land);
      beach_[k] = static_cast<float>(beach);
      path_[k] = path ? 1.0f : 0.0f;
    }
}

World::TerrainSample World::TerrainAt(double x, double y) const {
  const double fx = std::clamp((x - grid_min_.x()) / kCell, 0.0, nx_ - 1e-6);
  const double fy = std::clamp((y - grid_min_.y()) / kCell, 0.0, ny_ - 1e-6);
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double u = fx - i, v = fy - j;
  const size_t w = nx_ + 1, k = static_cast<size_t>(j) * w + i;
  auto lerp = [&](const std::vector<float>& f) {
    return (1 - v) * ((1 - u) * f[k] + u * f[k + 1]) + v * ((1 - u) * f[k + w] + u * f[k + w + 1]);
  };
  return {lerp(land_distance_), lerp(beach_), lerp(path_)};
}

}  // namespace rivage::sim
