// Scene authoring of the simulated world (world.h): trees, shrubs, boulders, reeds, buildings
// and benches from small factories (world_authoring.h); the recorded changes are in
// world_changes.cc.
#include "core/sim/world_authoring.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/sim/random.h"

namespace rivage::sim {
namespace {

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

}  // namespace

void AppendTree(std::vector<Primitive>* out, const Eigen::Vector3d& base, int kind, double height,
                uint64_t seed, long appear, long vanish) {
  Rng rng(seed);
  const double tint = rng.Uniform();
  auto add = [&](Primitive p) {
    p.tint = tint;
    if (p.appear_day == LONG_MIN) p.appear_day = appear;
    if (p.vanish_day == LONG_MAX) p.vanish_day = vanish;
    out->push_back(p);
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

void AppendBuilding(std::vector<Primitive>* out, const Eigen::Vector2d& p, double z0, double yaw,
                    double len, double wid, double h, double tint) {
  Primitive wall;
  wall.shape = Shape::kBox;
  wall.material = Material::kBrick;
  wall.a = Eigen::Vector3d(p.x(), p.y(), z0 + h / 2);
  wall.b = Eigen::Vector3d(len / 2, wid / 2, h / 2);
  wall.yaw = yaw;
  wall.tint = tint;
  out->push_back(wall);
  Primitive roof = wall;
  roof.material = Material::kRoof;
  roof.a.z() = z0 + h + 0.25;
  roof.b = Eigen::Vector3d(len / 2 + 0.4, wid / 2 + 0.4, 0.25);
  out->push_back(roof);
  Primitive ridge = roof;  // a narrower upper storey reads as a pitched roof from the water
  ridge.a.z() = z0 + h + 0.5 + h * 0.12;
  ridge.b = Eigen::Vector3d(len / 2 + 0.2, wid / 4, h * 0.12);
  out->push_back(ridge);
}

void AppendBench(std::vector<Primitive>* out, const Eigen::Vector3d& ground, double yaw,
                 double half_length, double leg_offset, double tint, long vanish_day) {
  Primitive seat;
  seat.shape = Shape::kBox;
  seat.material = Material::kWood;
  seat.a = Eigen::Vector3d(ground.x(), ground.y(), ground.z() + 0.45);
  seat.b = Eigen::Vector3d(half_length, 0.22, 0.03);
  seat.yaw = yaw;
  seat.tint = tint;
  seat.vanish_day = vanish_day;
  out->push_back(seat);
  Primitive back = seat;
  back.a = Eigen::Vector3d(ground.x() + std::sin(yaw) * 0.22, ground.y() - std::cos(yaw) * 0.22,
                           ground.z() + 0.7);
  back.b = Eigen::Vector3d(half_length, 0.03, 0.2);
  out->push_back(back);
  for (int side = -1; side <= 1; side += 2) {
    Primitive leg = seat;
    leg.a = Eigen::Vector3d(ground.x() + std::cos(yaw) * leg_offset * side,
                            ground.y() + std::sin(yaw) * leg_offset * side, ground.z() + 0.22);
    leg.b = Eigen::Vector3d(0.04, 0.2, 0.22);
    out->push_back(leg);
  }
}

int World::Add(const Primitive& p) {
  Primitive q = p;
  ComputeBounds(&q);
  primitives_.push_back(q);
  return static_cast<int>(primitives_.size()) - 1;
}

// Through AppendTree; a member so that the vegetation's calls (and the order in which their
// arguments draw random numbers) stay as they were.
void World::AddTree(const Eigen::Vector3d& base, int kind, double height, uint64_t seed,
                    long appear, long vanish) {
  std::vector<Primitive> parts;
  AppendTree(&parts, base, kind, height, seed, appear, vanish);
  for (const Primitive& part : parts) Add(part);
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
    std::vector<Primitive> parts;
    AppendBuilding(&parts, p, TerrainHeight(p.x(), p.y()) - 0.5, yaw, len, wid, h, rng.Uniform());
    for (const Primitive& part : parts) Add(part);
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
    std::vector<Primitive> parts;
    AppendBench(&parts, Eigen::Vector3d(p.x(), p.y(), TerrainHeight(p.x(), p.y())), yaw, 0.8, 0.7,
                rng.Uniform());
    for (const Primitive& part : parts) Add(part);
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

}  // namespace rivage::sim
