#include "core/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "core/sim/random.h"
#include "core/util/error.h"

namespace rivage::sim {
namespace {

constexpr double kMeanWater = -0.9;              // the camera rides about 0.9 m above the water
constexpr double kBankFoot = kMeanWater - 0.45;  // terrain height at the shore line (d = 0)

double SmoothStep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

void ComputeBounds(Primitive* p) {
  p->cos_yaw = std::cos(p->yaw);
  p->sin_yaw = std::sin(p->yaw);
  if (p->shape == Shape::kEllipsoid) p->inv_radii = p->b.cwiseInverse();
  switch (p->shape) {
    case Shape::kEllipsoid:
      p->box_min = p->a - p->b;
      p->box_max = p->a + p->b;
      break;
    case Shape::kCylinder: {
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(p->radius);
      p->box_min = p->a.cwiseMin(p->b) - r;
      p->box_max = p->a.cwiseMax(p->b) + r;
      break;
    }
    case Shape::kBox: {
      const double c = std::abs(std::cos(p->yaw)), s = std::abs(std::sin(p->yaw));
      const Eigen::Vector3d e(c * p->b.x() + s * p->b.y(), s * p->b.x() + c * p->b.y(), p->b.z());
      p->box_min = p->a - e;
      p->box_max = p->a + e;
      break;
    }
  }
}

// Amanatides & Woo traversal of a 2D grid: calls visit(ix, iy, t_enter, t_exit) for each
// cell the ray crosses between t0 and t1, in order, until visit returns true.
template <typename Visit>
bool WalkGrid(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0, double t1, double gx,
              double gy, double cell, int nx, int ny, Visit visit) {
  const double px = o.x() + d.x() * t0 - gx, py = o.y() + d.y() * t0 - gy;
  int ix = std::clamp(static_cast<int>(std::floor(px / cell)), 0, nx - 1);
  int iy = std::clamp(static_cast<int>(std::floor(py / cell)), 0, ny - 1);
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dtx = d.x() != 0 ? cell / std::abs(d.x()) : inf;
  const double dty = d.y() != 0 ? cell / std::abs(d.y()) : inf;
  double tx = d.x() != 0 ? ((ix + (sx > 0 ? 1 : 0)) * cell - (o.x() - gx)) / d.x() : inf;
  double ty = d.y() != 0 ? ((iy + (sy > 0 ? 1 : 0)) * cell - (o.y() - gy)) / d.y() : inf;
  double t = t0;
  while (t < t1) {
    const double t_exit = std::min({tx, ty, t1});
    if (visit(ix, iy, t, t_exit)) return true;
    t = t_exit;
    if (tx < ty) {
      ix += sx;
      tx += dtx;
      if (ix < 0 || ix >= nx) break;
    } else {
      iy += sy;
      ty += dty;
      if (iy < 0 || iy >= ny) break;
    }
  }
  return false;
}

}  // namespace

void WorldOptions::Check() const {
  RIVAGE_CHECK(static_cast<int>(change_days.size()) <= World::kNumChanges,
               "WorldOptions.change_days: at most 6 changes");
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

int World::Add(const Primitive& p) {
  Primitive q = p;
  ComputeBounds(&q);
  primitives_.push_back(q);
  return static_cast<int>(primitives_.size()) - 1;
}

void World::AddTree(const Eigen::Vector3d& base, int kind, double height, uint64_t seed,
                    long appear, long vanish, std::vector<int>* ids) {
  Rng rng(seed);
  const double tint = rng.Uniform();
  auto add = [&](Primitive p) {
    p.tint = tint;
    if (p.appear_day == LONG_MIN) p.appear_day = appear;
    if (p.vanish_day == LONG_MAX) p.vanish_day = vanish;
    const int id = Add(p);
    if (ids) ids->push_back(id);
  };
  auto cylinder = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, Material m) {
    Primitive p;
    p.shape = Shape::kCylinder;
    p.material = m;
    p.a = a;
    p.b = b;
    p.radius = r;
    p.u = rng.Uniform();
    add(p);
  };
  auto blob = [&](const Eigen::Vector3d& c, const Eigen::Vector3d& r, Material m, bool flowering) {
    Primitive p;
    p.shape = Shape::kEllipsoid;
    p.material = m;
    p.a = c;
    p.b = r;
    p.u = rng.Uniform();
    p.flowering = flowering;
    add(p);
  };
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (kind == 1) {  // conifer: a straight trunk under stacked tiers of needles
    const double r0 = 0.012 * height + rng.Uniform(0.03, 0.08);
    cylinder(base - 0.3 * up, base + 0.97 * height * up, r0, Material::kBark);
    const int tiers = rng.UniformInt(6, 9);
    for (int k = 0; k < tiers; ++k) {
      const double f = 0.22 + 0.75 * k / (tiers - 1.0);
      const double rad = (0.26 - 0.22 * f) * height * rng.Uniform(0.85, 1.15);
      for (int m = 0; m < 2; ++m) {
        const Eigen::Vector3d off(rng.Uniform(-0.2, 0.2) * rad, rng.Uniform(-0.2, 0.2) * rad, 0);
        blob(base + f * height * up + off, Eigen::Vector3d(rad, rad, 0.09 * height + 0.3),
             Material::kNeedles, false);
      }
    }
    return;
  }
  if (kind == 4) {  // shrub: a few low leafy blobs
    const int n = rng.UniformInt(3, 6);
    const bool flowering = rng.Chance(0.35);
    for (int k = 0; k < n; ++k) {
      const double r = rng.Uniform(0.6, 1.3) * height / 2.0;
      const Eigen::Vector3d off(rng.Uniform(-1, 1) * height * 0.6,
                                rng.Uniform(-1, 1) * height * 0.6, 0);
      blob(base + off + Eigen::Vector3d(0, 0, r * 0.7), Eigen::Vector3d(r * 1.1, r * 1.1, r * 0.9),
           Material::kShrub, flowering);
    }
    // Stems show in winter.
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d tip =
          base + Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), 1.2) * height * 0.45;
      cylinder(base, tip, 0.025, Material::kBark);
    }
    return;
  }
  // Broadleaf (0), birch (2), willow (3): trunk, main branches, twigs, a crown of blobs.
  const bool birch = kind == 2, willow = kind == 3;
  const Material bark = birch ? Material::kBirchBark : Material::kBark;
  const double r0 = (birch ? 0.008 : 0.014) * height + rng.Uniform(0.03, 0.1);
  const Eigen::Vector3d lean(rng.Uniform(-0.06, 0.06), rng.Uniform(-0.06, 0.06), 1.0);
  const double crown_z = (willow ? 0.5 : birch ? 0.62 : 0.55) * height;
  const double crown_r = (willow ? 0.36 : birch ? 0.2 : 0.3) * height * rng.Uniform(0.85, 1.15);
  const Eigen::Vector3d crown = base + lean * crown_z;
  cylinder(base - 0.3 * up, base + lean * (crown_z + 0.25 * crown_r), r0, bark);
  const int branches = rng.UniformInt(5, 8);
  const bool flowering = !birch && !willow && rng.Chance(0.25);
  for (int k = 0; k < branches; ++k) {
    const double az = 2 * M_PI * (k + rng.Uniform(-0.3, 0.3)) / branches;
    const double h0 = crown_z - crown_r * rng.Uniform(0.2, 0.7);
    const Eigen::Vector3d start = base + lean * h0;
    const Eigen::Vector3d dir(std::cos(az), std::sin(az),
                              rng.Uniform(0.5, 1.2) * (willow ? 0.6 : 1.0));
    const Eigen::Vector3d tip = start + dir.normalized() * crown_r * rng.Uniform(0.8, 1.1);
    cylinder(start, tip, r0 * 0.4, bark);
    for (int m = 0; m < 2; ++m) {
      const Eigen::Vector3d mid = start + (tip - start) * rng.Uniform(0.4, 0.8);
      const Eigen::Vector3d twig =
          mid + Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(0, 1)) *
                    crown_r * 0.45;
      cylinder(mid, twig, std::max(0.03, r0 * 0.15), bark);
    }
  }
  const int blobs = rng.UniformInt(12, 18);
  for (int k = 0; k < blobs; ++k) {
    Eigen::Vector3d off;
    do off = Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    while (off.squaredNorm() > 1.0);
    const double r = crown_r * rng.Uniform(0.38, 0.55);
    Eigen::Vector3d c = crown + off.cwiseProduct(Eigen::Vector3d(0.7, 0.7, 0.55)) * crown_r;
    if (willow) c.z() -= 0.3 * crown_r * (off.head<2>().norm());
    blob(c, Eigen::Vector3d(r, r, r * (willow ? 1.1 : 0.8)), Material::kLeaves, flowering);
  }
}

void World::PlaceStructures() {
  // Buildings sit behind the trees, a few metres to 50 m from the water, square to the shore.
  Rng rng(HashCombine(options_.seed, 3));
  auto shore_frame = [&](double s, double inland, Eigen::Vector2d* p, double* yaw) {
    const Eigen::Vector2d q = main_loop_.At(s);
    const Eigen::Vector2d t = main_loop_.TangentAt(s);
    const Eigen::Vector2d right(t.y(), -t.x());  // starboard: towards the main shore
    *p = q + right * (options_.path_offset + inland);
    *yaw = std::atan2(t.y(), t.x());
  };
  auto building = [&](double s, double inland, double len, double wid, double h) {
    Eigen::Vector2d p;
    double yaw;
    shore_frame(s, inland, &p, &yaw);
    const double z0 = TerrainHeight(p.x(), p.y()) - 0.5;
    Primitive wall;
    wall.shape = Shape::kBox;
    wall.material = Material::kBrick;
    wall.a = Eigen::Vector3d(p.x(), p.y(), z0 + h / 2);
    wall.b = Eigen::Vector3d(len / 2, wid / 2, h / 2);
    wall.yaw = yaw;
    wall.tint = rng.Uniform();
    Add(wall);
    Primitive roof = wall;
    roof.material = Material::kRoof;
    roof.a.z() = z0 + h + 0.25;
    roof.b = Eigen::Vector3d(len / 2 + 0.4, wid / 2 + 0.4, 0.25);
    Add(roof);
    Primitive ridge = roof;  // a narrower upper storey reads as a pitched roof from the water
    ridge.a.z() = z0 + h + 0.5 + h * 0.12;
    ridge.b = Eigen::Vector3d(len / 2 + 0.2, wid / 4, h * 0.12);
    Add(ridge);
  };
  building(tiny_start_ + 55.0, 30.0, 16.0, 9.0, 7.0);  // behind the tiny preset's trees
  building(tiny_start_ + 12.0, 42.0, 11.0, 8.0, 9.0);
  const int count = 5;
  for (int k = 0; k < count; ++k) {
    const double s = std::fmod(
        tiny_start_ + 150.0 + k * (main_loop_.length - 250.0) / count + rng.Uniform(0, 60),
        main_loop_.length);
    building(s, rng.Uniform(20, 45), rng.Uniform(8, 18), rng.Uniform(6, 10), rng.Uniform(4, 9));
  }
  // Benches on the path, facing the lake.
  for (double s = rng.Uniform(0, 30); s < main_loop_.length; s += rng.Uniform(45, 80)) {
    if (std::abs(s - (tiny_start_ + 40.0)) < 15.0) continue;  // the tiny stretch gets its own bench
    Eigen::Vector2d p;
    double yaw;
    shore_frame(s, 9.0, &p, &yaw);
    const double z0 = TerrainHeight(p.x(), p.y());
    Primitive seat;
    seat.shape = Shape::kBox;
    seat.material = Material::kWood;
    seat.a = Eigen::Vector3d(p.x(), p.y(), z0 + 0.45);
    seat.b = Eigen::Vector3d(0.8, 0.22, 0.03);
    seat.yaw = yaw;
    seat.tint = rng.Uniform();
    Add(seat);
    Primitive back = seat;
    const Eigen::Vector2d right(std::sin(yaw), -std::cos(yaw));
    back.a = Eigen::Vector3d(p.x() + right.x() * 0.22, p.y() + right.y() * 0.22, z0 + 0.7);
    back.b = Eigen::Vector3d(0.8, 0.03, 0.2);
    Add(back);
    for (int side = -1; side <= 1; side += 2) {
      Primitive leg = seat;
      const Eigen::Vector2d along(std::cos(yaw), std::sin(yaw));
      leg.a = Eigen::Vector3d(p.x() + along.x() * 0.7 * side, p.y() + along.y() * 0.7 * side,
                              z0 + 0.22);
      leg.b = Eigen::Vector3d(0.04, 0.2, 0.22);
      Add(leg);
    }
  }
}

void World::PlaceChanges() {
  // Six changes, four of them on the tiny preset's stretch so short surveys see them.
  Rng rng(HashCombine(options_.seed, 5));
  auto day = [&](int id) {
    return id - 1 < static_cast<int>(options_.change_days.size()) ? options_.change_days[id - 1]
                                                                  : LONG_MAX;
  };
  auto shore_point = [&](double s, double inland) {
    const Eigen::Vector2d q = main_loop_.At(s);
    const Eigen::Vector2d t = main_loop_.TangentAt(s);
    const Eigen::Vector2d p = q + Eigen::Vector2d(t.y(), -t.x()) * (options_.path_offset + inland);
    return Eigen::Vector3d(p.x(), p.y(), TerrainHeight(p.x(), p.y()));
  };
  auto record = [&](int id, const char* kind, const Eigen::Vector3d& where, double radius) {
    WorldChange c;
    c.id = id;
    c.kind = kind;
    c.position = where;
    c.radius = radius;
    c.day = day(id);
    changes_.push_back(c);
  };

  {  // 1: a branch is cut from a broadleaf tree near the water.
    const Eigen::Vector3d base = shore_point(tiny_start_ + 25.0, 3.0);
    AddTree(base, 0, 11.0, HashCombine(options_.seed, 101), LONG_MIN, LONG_MAX);
    const Eigen::Vector2d t = main_loop_.TangentAt(tiny_start_ + 25.0);
    const Eigen::Vector3d toward_water(-t.y(), t.x(), 0.0);
    const Eigen::Vector3d start = base + Eigen::Vector3d(0, 0, 3.2);
    const Eigen::Vector3d tip = start + (toward_water * 3.5 + Eigen::Vector3d(0, 0, 1.2));
    Primitive branch;
    branch.shape = Shape::kCylinder;
    branch.material = Material::kBark;
    branch.a = start;
    branch.b = tip;
    branch.radius = 0.09;
    branch.vanish_day = day(1);
    Add(branch);
    for (int k = 0; k < 3; ++k) {
      Primitive leaves;
      leaves.shape = Shape::kEllipsoid;
      leaves.material = Material::kLeaves;
      leaves.a = tip + Eigen::Vector3d(rng.Uniform(-0.6, 0.6), rng.Uniform(-0.6, 0.6),
                                       rng.Uniform(-0.2, 0.5));
      leaves.b = Eigen::Vector3d(1.0, 1.0, 0.8);
      leaves.u = rng.Uniform(0, 0.5);
      leaves.vanish_day = day(1);
      Add(leaves);
    }
    record(1, "cut_branch", (start + tip) / 2, 2.5);
  }
  {  // 2: the top of a conifer is removed.
    const Eigen::Vector3d base = shore_point(tiny_start_ + 48.0, 6.0);
    const double h = 15.0;
    Rng tr(HashCombine(options_.seed, 102));
    Primitive trunk;
    trunk.shape = Shape::kCylinder;
    trunk.material = Material::kBark;
    trunk.a = base - Eigen::Vector3d(0, 0, 0.3);
    trunk.b = base + Eigen::Vector3d(0, 0, 0.65 * h);
    trunk.radius = 0.25;
    Add(trunk);
    Primitive top = trunk;
    top.a = trunk.b;
    top.b = base + Eigen::Vector3d(0, 0, 0.97 * h);
    top.radius = 0.16;
    top.vanish_day = day(2);
    Add(top);
    for (int k = 0; k < 8; ++k) {
      const double f = 0.22 + 0.75 * k / 7.0;
      const double rad = (0.26 - 0.22 * f) * h;
      Primitive tier;
      tier.shape = Shape::kEllipsoid;
      tier.material = Material::kNeedles;
      tier.a = base + Eigen::Vector3d(tr.Uniform(-0.2, 0.2), tr.Uniform(-0.2, 0.2), f * h);
      tier.b = Eigen::Vector3d(rad, rad, 0.09 * h + 0.3);
      tier.tint = 0.4;
      if (f > 0.68) tier.vanish_day = day(2);
      Add(tier);
    }
    record(2, "removed_treetop", base + Eigen::Vector3d(0, 0, 0.82 * h), 3.0);
  }
  {  // 3: a rowing boat is pulled up on the bank.
    const double s = tiny_start_ + 68.0;
    const Eigen::Vector3d p = shore_point(s, 0.8);
    const Eigen::Vector2d t = main_loop_.TangentAt(s);
    Primitive hull;
    hull.shape = Shape::kBox;
    hull.material = Material::kHull;
    hull.a = Eigen::Vector3d(p.x(), p.y(), std::max(p.z(), kMeanWater) + 0.25);
    hull.b = Eigen::Vector3d(2.1, 0.7, 0.3);
    hull.yaw = std::atan2(t.y(), t.x()) + 0.3;
    hull.tint = 0.2;
    hull.appear_day = day(3);
    Add(hull);
    Primitive seat = hull;
    seat.material = Material::kWood;
    seat.a.z() += 0.32;
    seat.b = Eigen::Vector3d(0.2, 0.65, 0.04);
    Add(seat);
    record(3, "new_object", hull.a, 2.5);
  }
  {  // 4: the bench on the path goes.
    const double s = tiny_start_ + 40.0;
    const Eigen::Vector3d p = shore_point(s, 9.0);
    const Eigen::Vector2d t = main_loop_.TangentAt(s);
    const double yaw = std::atan2(t.y(), t.x());
    Primitive seat;
    seat.shape = Shape::kBox;
    seat.material = Material::kWood;
    seat.a = p + Eigen::Vector3d(0, 0, 0.45);
    seat.b = Eigen::Vector3d(0.9, 0.22, 0.03);
    seat.yaw = yaw;
    seat.vanish_day = day(4);
    Add(seat);
    Primitive back = seat;
    back.a = p + Eigen::Vector3d(std::sin(yaw) * 0.22, -std::cos(yaw) * 0.22, 0.7);
    back.b = Eigen::Vector3d(0.9, 0.03, 0.2);
    Add(back);
    for (int side = -1; side <= 1; side += 2) {
      Primitive leg = seat;
      leg.a = p + Eigen::Vector3d(std::cos(yaw) * 0.8 * side, std::sin(yaw) * 0.8 * side, 0.22);
      leg.b = Eigen::Vector3d(0.04, 0.2, 0.22);
      Add(leg);
    }
    record(4, "removed_object", p + Eigen::Vector3d(0, 0, 0.5), 1.5);
  }
  {  // 5: a tree falls into the water (paper §7.1, Fig. 18).
    const double s = std::fmod(tiny_start_ + 260.0, main_loop_.length);
    const Eigen::Vector3d base = shore_point(s, 1.5);
    AddTree(base, 0, 12.0, HashCombine(options_.seed, 105), LONG_MIN, day(5));
    const Eigen::Vector2d t = main_loop_.TangentAt(s);
    const Eigen::Vector3d toward_water(-t.y(), t.x(), 0.0);
    const Eigen::Vector3d dir =
        (toward_water * 0.9 + Eigen::Vector3d(t.x(), t.y(), 0) * 0.4).normalized();
    Primitive trunk;
    trunk.shape = Shape::kCylinder;
    trunk.material = Material::kBark;
    trunk.a = base + Eigen::Vector3d(0, 0, 0.2);
    trunk.b = base + dir * 10.0 + Eigen::Vector3d(0, 0, kMeanWater - base.z() - 0.1);
    trunk.radius = 0.28;
    trunk.appear_day = day(5);
    Add(trunk);
    for (int k = 0; k < 6; ++k) {
      const Eigen::Vector3d from = trunk.a + (trunk.b - trunk.a) * rng.Uniform(0.4, 0.95);
      const Eigen::Vector3d to =
          from + Eigen::Vector3d(rng.Uniform(-2, 2), rng.Uniform(-2, 2), rng.Uniform(0.3, 2.0));
      Primitive branch = trunk;
      branch.a = from;
      branch.b = to;
      branch.radius = 0.07;
      Add(branch);
    }
    record(5, "fallen_tree", base + dir * 5.0, 6.0);
  }
  {  // 6: a boat is moored at the island.
    const double s = island_loop_.length * 0.3;
    const Eigen::Vector2d q = island_loop_.At(s);
    const Eigen::Vector2d t = island_loop_.TangentAt(s);
    const Eigen::Vector2d p = q + Eigen::Vector2d(-t.y(), t.x()) * (options_.path_offset - 1.5);
    Primitive hull;
    hull.shape = Shape::kBox;
    hull.material = Material::kHull;
    hull.a = Eigen::Vector3d(p.x(), p.y(), kMeanWater + 0.15);
    hull.b = Eigen::Vector3d(2.4, 0.8, 0.35);
    hull.yaw = std::atan2(t.y(), t.x());
    hull.tint = 0.7;
    hull.appear_day = day(6);
    Add(hull);
    record(6, "new_object", hull.a, 2.8);
  }
}

void World::PlaceVegetation() {
  Rng rng(HashCombine(options_.seed, 4));
  // Footprints of what is already placed (buildings, benches, change objects): keep trees off.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> keep_out;
  for (const Primitive& p : primitives_)
    keep_out.emplace_back(p.box_min - Eigen::Vector3d(1.2, 1.2, 0),
                          p.box_max + Eigen::Vector3d(1.2, 1.2, 0));
  auto free_at = [&](const Eigen::Vector2d& p, double r) {
    for (const auto& [lo, hi] : keep_out)
      if (p.x() > lo.x() - r && p.x() < hi.x() + r && p.y() > lo.y() - r && p.y() < hi.y() + r)
        return false;
    return true;
  };
  auto plant_along = [&](const Loop& loop, bool main) {
    const double side =
        main ? 1.0 : -1.0;  // main: land on the right of travel; island: on the left
    auto at = [&](double s, double inland) {
      const Eigen::Vector2d t = loop.TangentAt(s);
      return Eigen::Vector2d(loop.At(s) + side * Eigen::Vector2d(t.y(), -t.x()) *
                                              (options_.path_offset + inland));
    };
    // Trees in several rows, densest near the water.
    for (double s = 0; s < loop.length; s += rng.Uniform(main ? 1.8 : 1.6, main ? 4.0 : 3.5)) {
      const double inland =
          main ? 1.0 + 40.0 * std::pow(rng.Uniform(), 2.2) : 1.0 + 22.0 * rng.Uniform();
      const Eigen::Vector2d p = at(s, inland);
      if (LandDistance(p.x(), p.y()) < 0.8 || !free_at(p, 1.0) || (main && OnPath(p.x(), p.y())))
        continue;
      const double roll = rng.Uniform();
      int kind = roll < 0.45 ? 0 : roll < 0.65 ? 1 : roll < 0.8 ? 2 : roll < 0.9 ? 3 : 4;
      if (kind == 3 && inland > 6) kind = 0;  // willows by the water
      const double height = kind == 4 ? rng.Uniform(1.5, 3.0) : rng.Uniform(7.0, 19.0);
      AddTree(Eigen::Vector3d(p.x(), p.y(), TerrainHeight(p.x(), p.y())), kind, height, rng.Next(),
              LONG_MIN, LONG_MAX);
    }
    // Shrubs along the water's edge.
    for (double s = 0; s < loop.length; s += rng.Uniform(0.9, 2.4)) {
      // Mostly along the water's edge, some further up the bank.
      const Eigen::Vector2d p =
          at(s, rng.Chance(0.7) ? rng.Uniform(0.8, 5.0) : rng.Uniform(5.0, 14.0));
      if (!free_at(p, 0.5) || BeachAmount(p.x(), p.y()) > 0.5 || (main && OnPath(p.x(), p.y())))
        continue;
      AddTree(Eigen::Vector3d(p.x(), p.y(), TerrainHeight(p.x(), p.y())), 4, rng.Uniform(2.0, 4.5),
              rng.Next(), LONG_MIN, LONG_MAX);
    }
    // Boulders: clusters at the waterline and a few in the grass.
    for (double s = rng.Uniform(0, 20); s < loop.length; s += rng.Uniform(8.0, 25.0)) {
      const int n = rng.UniformInt(1, 4);
      const double inland0 = rng.Chance(0.75) ? rng.Uniform(-0.8, 1.5) : rng.Uniform(3, 15);
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector2d p = at(s + rng.Uniform(-2, 2), inland0 + rng.Uniform(-0.7, 0.7));
        if (!free_at(p, 0.3)) continue;
        const double r = rng.Uniform(0.25, 0.9);
        Primitive stone;
        stone.shape = Shape::kEllipsoid;
        stone.material = Material::kStone;
        stone.a = Eigen::Vector3d(
            p.x(), p.y(), std::max(TerrainHeight(p.x(), p.y()), kMeanWater - 0.3) + 0.1 * r);
        stone.b = Eigen::Vector3d(r * rng.Uniform(0.9, 1.4), r * rng.Uniform(0.9, 1.4),
                                  r * rng.Uniform(0.55, 0.8));
        stone.u = rng.Uniform();
        stone.tint = rng.Uniform();
        Add(stone);
      }
    }
    // Reed beds in the shallows where the bank is not a beach: tall narrow clumps.
    for (double s = 0; s < loop.length; s += rng.Uniform(0.8, 1.6)) {
      const double n = ValueNoise2(HashCombine(options_.seed, main ? 31 : 32), s / 25.0, 0.5);
      if (n < 0.68) continue;
      const Eigen::Vector2d p = at(s, rng.Uniform(-2.0, 0.3));
      if (BeachAmount(p.x(), p.y()) > 0.2 || !free_at(p, 0.3)) continue;
      Primitive reeds;
      reeds.shape = Shape::kEllipsoid;
      reeds.material = Material::kReeds;
      const double h = rng.Uniform(0.9, 1.6);
      reeds.a = Eigen::Vector3d(p.x(), p.y(), kMeanWater - 0.2);
      reeds.b = Eigen::Vector3d(rng.Uniform(0.35, 0.7), rng.Uniform(0.35, 0.7), h);
      reeds.u = rng.Uniform();
      reeds.tint = rng.Uniform();
      Add(reeds);
    }
  };
  plant_along(main_loop_, true);
  plant_along(island_loop_, false);
}

void World::BuildGrid() {
  std::vector<uint32_t> counts(static_cast<size_t>(nx_) * ny_ + 1, 0);
  auto cell_range = [&](const Primitive& p, int* i0, int* i1, int* j0, int* j1) {
    *i0 = std::clamp(static_cast<int>(std::floor((p.box_min.x() - grid_min_.x()) / kCell)), 0,
                     nx_ - 1);
    *i1 = std::clamp(static_cast<int>(std::floor((p.box_max.x() - grid_min_.x()) / kCell)), 0,
                     nx_ - 1);
    *j0 = std::clamp(static_cast<int>(std::floor((p.box_min.y() - grid_min_.y()) / kCell)), 0,
                     ny_ - 1);
    *j1 = std::clamp(static_cast<int>(std::floor((p.box_max.y() - grid_min_.y()) / kCell)), 0,
                     ny_ - 1);
  };
  cell_max_z_.assign(static_cast<size_t>(nx_) * ny_, -1e9f);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const size_t w = nx_ + 1;
      cell_max_z_[static_cast<size_t>(j) * nx_ + i] =
          std::max({heights_[j * w + i], heights_[j * w + i + 1], heights_[(j + 1) * w + i],
                    heights_[(j + 1) * w + i + 1]});
    }
  terrain_max_z_ = cell_max_z_;
  for (const Primitive& p : primitives_) {
    int i0, i1, j0, j1;
    cell_range(p, &i0, &i1, &j0, &j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        ++counts[static_cast<size_t>(j) * nx_ + i];
        float& m = cell_max_z_[static_cast<size_t>(j) * nx_ + i];
        m = std::max(m, static_cast<float>(p.box_max.z()));
      }
  }
  cell_start_.assign(counts.size(), 0);
  for (size_t c = 1; c < counts.size(); ++c) cell_start_[c] = cell_start_[c - 1] + counts[c - 1];
  cell_items_.resize(cell_start_.back());
  std::vector<uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (size_t k = 0; k < primitives_.size(); ++k) {
    int i0, i1, j0, j1;
    cell_range(primitives_[k], &i0, &i1, &j0, &j1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        cell_items_[fill[static_cast<size_t>(j) * nx_ + i]++] = {
            static_cast<uint32_t>(k), static_cast<float>(primitives_[k].box_min.z()),
            static_cast<float>(primitives_[k].box_max.z())};
  }
  block_max_z_.assign(static_cast<size_t>(bx_) * by_, -1e9f);
  max_z_ = -1e9;
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const float m = cell_max_z_[static_cast<size_t>(j) * nx_ + i];
      float& b = block_max_z_[static_cast<size_t>(j / kBlock) * bx_ + i / kBlock];
      b = std::max(b, m);
      max_z_ = std::max(max_z_, static_cast<double>(m));
    }
}

bool World::Present(const Primitive& p, const Appearance& app) const {
  if (app.day < p.appear_day || app.day >= p.vanish_day) return false;
  if (p.material == Material::kLeaves || p.material == Material::kShrub)
    return app.foliage > 0.05 + 0.8 * p.u;  // leaf-out order differs blob by blob
  return true;
}

bool World::LeafGap(const Primitive& p, const Eigen::Vector3d& q, const Appearance& app,
                    double edge) const {
  const uint64_t seed = options_.seed * 31 + 7;
  switch (p.material) {
    case Material::kLeaves:
    case Material::kShrub: {
      const double n = 0.65 * ValueNoise3(seed, q.x() * 3.2, q.y() * 3.2, q.z() * 3.2) +
                       0.35 * ValueNoise3(seed + 1, q.x() * 9.0, q.y() * 9.0, q.z() * 9.0);
      const double density = std::clamp((app.foliage - 0.8 * p.u) / 0.4, 0.0, 1.0);
      return n > 0.44 + 0.2 * density - 0.3 * edge;
    }
    case Material::kNeedles: {
      const double n = ValueNoise3(seed + 2, q.x() * 4.0, q.y() * 4.0, q.z() * 6.0);
      return n > 0.66 - 0.3 * edge;
    }
    case Material::kReeds: {
      const double n = ValueNoise3(seed + 3, q.x() * 14.0, q.y() * 14.0, q.z() * 0.7);
      return n > 0.5 + 0.2 * (1.0 - edge) - 0.25 * edge ||
             q.z() >
                 p.a.z() + p.b.z() * (0.4 + 0.6 * ValueNoise3(seed + 4, q.x() * 9, q.y() * 9, 0));
    }
    default:
      return false;
  }
}

bool World::IntersectPrimitive(int index, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                               double t_min, double t_max, const Appearance& app, Hit* hit) const {
  const Primitive& p = primitives_[index];
  if (!Present(p, app)) return false;
  switch (p.shape) {
    case Shape::kEllipsoid: {
      const Eigen::Vector3d& inv = p.inv_radii;
      const Eigen::Vector3d oo = (o - p.a).cwiseProduct(inv), dd = d.cwiseProduct(inv);
      const double a = dd.squaredNorm(), b = oo.dot(dd), c = oo.squaredNorm() - 1.0;
      const double disc = b * b - a * c;
      if (disc <= 0) return false;
      const double sq = std::sqrt(disc);
      const double roots[2] = {(-b - sq) / a, (-b + sq) / a};
      const bool foliage = p.material == Material::kLeaves || p.material == Material::kShrub ||
                           p.material == Material::kNeedles || p.material == Material::kReeds;
      for (int k = 0; k < 2; ++k) {
        const double t = roots[k];
        if (t <= t_min || t >= t_max) continue;
        const Eigen::Vector3d q = o + d * t;
        Eigen::Vector3d n = (q - p.a).cwiseProduct(inv).cwiseProduct(inv).normalized();
        if (foliage && LeafGap(p, q, app, 1.0 - std::abs(n.dot(d)))) continue;
        if (k == 1) n = -n;  // the far side of a canopy, seen from inside
        hit->t = t;
        hit->point = q;
        hit->normal = n;
        hit->primitive = index;
        hit->material = p.material;
        return true;
      }
      return false;
    }
    case Shape::kCylinder: {
      const Eigen::Vector3d axis = p.b - p.a;
      const double len = axis.norm();
      const Eigen::Vector3d w = axis / len;
      const Eigen::Vector3d oc = o - p.a;
      const double dw = d.dot(w), ow = oc.dot(w);
      const Eigen::Vector3d dp = d - dw * w, op = oc - ow * w;
      double best = t_max;
      Eigen::Vector3d normal = w;
      const double a = dp.squaredNorm(), b = op.dot(dp), c = op.squaredNorm() - p.radius * p.radius;
      if (a > 1e-12) {
        const double disc = b * b - a * c;
        if (disc > 0) {
          const double sq = std::sqrt(disc);
          for (double t : {(-b - sq) / a, (-b + sq) / a}) {
            if (t <= t_min || t >= best) continue;
            const double h = ow + t * dw;
            if (h < 0 || h > len) continue;
            best = t;
            normal = (op + t * dp) / p.radius;
            break;
          }
        }
      }
      if (std::abs(dw) > 1e-12) {
        for (double h : {0.0, len}) {
          const double t = (h - ow) / dw;
          if (t <= t_min || t >= best) continue;
          if ((op + t * dp).squaredNorm() > p.radius * p.radius) continue;
          best = t;
          normal = h == 0.0 ? -w : w;
        }
      }
      if (best >= t_max) return false;
      hit->t = best;
      hit->point = o + d * best;
      hit->normal = normal.normalized();
      hit->primitive = index;
      hit->material = p.material;
      hit->local =
          Eigen::Vector3d(std::atan2(op.y() + best * dp.y(), op.x() + best * dp.x()) * p.radius,
                          ow + best * dw, 0.0);
      return true;
    }
    case Shape::kBox: {
      const double c = p.cos_yaw, s = p.sin_yaw;
      const Eigen::Vector3d rel = o - p.a;
      const Eigen::Vector3d lo(c * rel.x() + s * rel.y(), -s * rel.x() + c * rel.y(), rel.z());
      const Eigen::Vector3d ld(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
      double t0 = t_min, t1 = t_max;
      int axis_near = -1;
      double sign_near = 0;
      for (int k = 0; k < 3; ++k) {
        if (std::abs(ld[k]) < 1e-12) {
          if (std::abs(lo[k]) > p.b[k]) return false;
          continue;
        }
        double ta = (-p.b[k] - lo[k]) / ld[k], tb = (p.b[k] - lo[k]) / ld[k];
        double sgn = -1;
        if (ta > tb) {
          std::swap(ta, tb);
          sgn = 1;
        }
        if (ta > t0) {
          t0 = ta;
          axis_near = k;
          sign_near = sgn;
        }
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
      }
      if (axis_near < 0) return false;  // origin inside the box
      Eigen::Vector3d ln = Eigen::Vector3d::Zero();
      ln[axis_near] = sign_near;
      hit->t = t0;
      hit->point = o + d * t0;
      hit->normal = Eigen::Vector3d(c * ln.x() - s * ln.y(), s * ln.x() + c * ln.y(), ln.z());
      hit->primitive = index;
      hit->material = p.material;
      hit->local = lo + ld * t0;
      return true;
    }
  }
  return false;
}

bool World::IntersectTerrainCell(int i, int j, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                 double t_min, double t_max, Hit* hit) const {
  const size_t w = nx_ + 1;
  const double x0 = grid_min_.x() + i * kCell, y0 = grid_min_.y() + j * kCell;
  const double h00 = heights_[j * w + i], h10 = heights_[j * w + i + 1];
  const double h01 = heights_[(j + 1) * w + i], h11 = heights_[(j + 1) * w + i + 1];
  const Eigen::Vector3d p00(x0, y0, h00), p10(x0 + kCell, y0, h10), p01(x0, y0 + kCell, h01),
      p11(x0 + kCell, y0 + kCell, h11);
  bool found = false;
  double best = t_max;
  auto triangle = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c) {
    const Eigen::Vector3d e1 = b - a, e2 = c - a;
    const Eigen::Vector3d pv = d.cross(e2);
    const double det = e1.dot(pv);
    if (std::abs(det) < 1e-14) return;
    const double inv = 1.0 / det;
    const Eigen::Vector3d tv = o - a;
    const double u = tv.dot(pv) * inv;
    if (u < 0 || u > 1) return;
    const Eigen::Vector3d qv = tv.cross(e1);
    const double v = d.dot(qv) * inv;
    if (v < 0 || u + v > 1) return;
    const double t = e2.dot(qv) * inv;
    if (t <= t_min || t >= best) return;
    best = t;
    found = true;
  };
  triangle(p00, p10, p11);
  triangle(p00, p11, p01);
  if (!found) return false;
  hit->t = best;
  hit->point = o + d * best;
  // Smooth shading normal from the bilinear patch's gradient.
  const double fx = std::clamp((hit->point.x() - x0) / kCell, 0.0, 1.0);
  const double fy = std::clamp((hit->point.y() - y0) / kCell, 0.0, 1.0);
  const double dhdx = ((1 - fy) * (h10 - h00) + fy * (h11 - h01)) / kCell;
  const double dhdy = ((1 - fx) * (h01 - h00) + fx * (h11 - h10)) / kCell;
  hit->normal = Eigen::Vector3d(-dhdx, -dhdy, 1.0).normalized();
  hit->primitive = -1;
  hit->material = Material::kTerrain;
  return true;
}

template <bool kAnyHit>
bool World::Trace(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min, double t_max,
                  const Appearance& app, Hit* hit) const {
  // Clip to the grid's box and to the height below which the water or ground stops rays.
  double t0 = t_min, t1 = t_max;
  const double gx1 = grid_min_.x() + nx_ * kCell, gy1 = grid_min_.y() + ny_ * kCell;
  const double lo[2] = {grid_min_.x(), grid_min_.y()}, hi[2] = {gx1, gy1};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < lo[k] || o[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (d.z() > 1e-12) t1 = std::min(t1, (max_z_ - o.z()) / d.z());
  if (o.z() > max_z_ && d.z() >= 0) return false;
  if (d.z() < -1e-12 && o.z() > max_z_) t0 = std::max(t0, (max_z_ - o.z()) / d.z());
  if (t0 >= t1) return false;

  Hit best;
  best.t = t1;
  bool found = false;
  // Primitives span several cells: test each once per ray (a miss stays a miss as the
  // nearest hit only gets nearer). Direct-mapped, so a collision merely re-tests.
  uint32_t mailbox[64];
  std::fill(std::begin(mailbox), std::end(mailbox), UINT32_MAX);
  const double block = kCell * kBlock;
  auto min_z = [&](double ta, double tb) { return o.z() + d.z() * (d.z() < 0 ? tb : ta); };
  WalkGrid(o, d, t0, t1, grid_min_.x(), grid_min_.y(), block, bx_, by_,
           [&](int bi, int bj, double ba, double bb) {
             if (min_z(ba, bb) > block_max_z_[static_cast<size_t>(bj) * bx_ + bi]) return false;
             return WalkGrid(
                 o, d, ba, bb, grid_min_.x(), grid_min_.y(), kCell, nx_, ny_,
                 [&](int i, int j, double ca, double cb) {
                   const size_t cell = static_cast<size_t>(j) * nx_ + i;
                   if (min_z(ca, cb) > cell_max_z_[cell]) return false;
                   Hit h;
                   if (min_z(ca, cb) <= terrain_max_z_[cell] &&
                       IntersectTerrainCell(i, j, o, d, t_min, best.t, &h)) {
                     best = h;
                     found = true;
                     if (kAnyHit) return true;
                   }
                   const double za = o.z() + d.z() * ca, zb = o.z() + d.z() * std::min(cb, best.t);
                   const float ray_lo = static_cast<float>(std::min(za, zb)) - 1e-3f,
                               ray_hi = static_cast<float>(std::max(za, zb)) + 1e-3f;
                   for (uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
                     const CellItem& item = cell_items_[k];
                     if (item.z_min > ray_hi || item.z_max < ray_lo) continue;
                     const uint32_t id = item.id;
                     if (mailbox[id & 63] == id) continue;
                     mailbox[id & 63] = id;
                     if (IntersectPrimitive(static_cast<int>(id), o, d, t_min, best.t, app, &h)) {
                       best = h;
                       found = true;
                       if (kAnyHit) return true;
                     }
                   }
                   return found && best.t <= cb;
                 });
           });
  if (found && hit) *hit = best;
  return found;
}

bool World::Intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min,
                      double t_max, const Appearance& appearance, Hit* hit) const {
  return Trace<false>(origin, direction, t_min, t_max, appearance, hit);
}

bool World::Occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                     const Appearance& appearance) const {
  return Trace<true>(origin, direction, 1e-3, t_max, appearance, nullptr);
}

}  // namespace rivage::sim
