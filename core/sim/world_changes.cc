// The world's recorded changes (world.h, ground truth for change detection): a table of
// what each one is, where, and the factory that builds it; four of the six are on the tiny
// preset's stretch of shore, so short surveys see them. Then WorldOptions::extra_changes more
// along the shore (for measuring change candidates), from their own random stream so that
// the six and the rest of the world do not move when none is asked for.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include "core/sim/random.h"
#include "core/sim/world_authoring.h"

namespace rivage::sim {
namespace {

// What a change's factory may use: the world built so far (shores, boat paths, terrain), the
// changes' random stream (shared, in id order) and the days of the changes.
struct ChangeSite {
  const World& world;
  double path_offset;
  const std::vector<long>& change_days;
  Rng& rng;
  std::vector<Primitive> out;  // the change's primitives, in order

  // The day change `id` happens; never when no day was given.
  long Day(int id) const {
    return id - 1 < static_cast<int>(change_days.size()) ? change_days[id - 1] : LONG_MAX;
  }
  // On the ground, `inland` metres beyond the shore from arc length s of the main boat path.
  Eigen::Vector3d ShorePoint(double s, double inland) const {
    const Eigen::Vector2d q = world.main_loop().At(s);
    const Eigen::Vector2d t = world.main_loop().TangentAt(s);
    const Eigen::Vector2d p = q + Eigen::Vector2d(t.y(), -t.x()) * (path_offset + inland);
    return Eigen::Vector3d(p.x(), p.y(), world.TerrainHeight(p.x(), p.y()));
  }
};

struct PlacedChange {
  Eigen::Vector3d position;
  double radius;
};

// 1: a branch is cut from a broadleaf tree near the water.
PlacedChange CutBranch(ChangeSite& site) {
  const Eigen::Vector3d base = site.ShorePoint(site.world.tiny_start() + 25.0, 3.0);
  AppendTree(&site.out, base, 0, 11.0, HashCombine(site.world.seed(), 101), LONG_MIN, LONG_MAX);
  const Eigen::Vector2d t = site.world.main_loop().TangentAt(site.world.tiny_start() + 25.0);
  const Eigen::Vector3d toward_water(-t.y(), t.x(), 0.0);
  const Eigen::Vector3d start = base + Eigen::Vector3d(0, 0, 3.2);
  const Eigen::Vector3d tip = start + (toward_water * 3.5 + Eigen::Vector3d(0, 0, 1.2));
  Primitive branch;
  branch.shape = Shape::kCylinder;
  branch.material = Material::kBark;
  branch.a = start;
  branch.b = tip;
  branch.radius = 0.09;
  branch.vanish_day = site.Day(1);
  site.out.push_back(branch);
  for (int k = 0; k < 3; ++k) {
    Primitive leaves;
    leaves.shape = Shape::kEllipsoid;
    leaves.material = Material::kLeaves;
    leaves.a = tip + Eigen::Vector3d(site.rng.Uniform(-0.6, 0.6), site.rng.Uniform(-0.6, 0.6),
                                     site.rng.Uniform(-0.2, 0.5));
    leaves.b = Eigen::Vector3d(1.0, 1.0, 0.8);
    leaves.u = site.rng.Uniform(0, 0.5);
    leaves.vanish_day = site.Day(1);
    site.out.push_back(leaves);
  }
  return {(start + tip) / 2, 2.5};
}

// 2: the top of a conifer is removed.
PlacedChange RemovedTreetop(ChangeSite& site) {
  const Eigen::Vector3d base = site.ShorePoint(site.world.tiny_start() + 48.0, 6.0);
  const double h = 15.0;
  Rng tr(HashCombine(site.world.seed(), 102));
  Primitive trunk;
  trunk.shape = Shape::kCylinder;
  trunk.material = Material::kBark;
  trunk.a = base - Eigen::Vector3d(0, 0, 0.3);
  trunk.b = base + Eigen::Vector3d(0, 0, 0.65 * h);
  trunk.radius = 0.25;
  site.out.push_back(trunk);
  Primitive top = trunk;
  top.a = trunk.b;
  top.b = base + Eigen::Vector3d(0, 0, 0.97 * h);
  top.radius = 0.16;
  top.vanish_day = site.Day(2);
  site.out.push_back(top);
  for (int k = 0; k < 8; ++k) {
    const double f = 0.22 + 0.75 * k / 7.0;
    const double rad = (0.26 - 0.22 * f) * h;
    Primitive tier;
    tier.shape = Shape::kEllipsoid;
    tier.material = Material::kNeedles;
    tier.a = base + Eigen::Vector3d(tr.Uniform(-0.2, 0.2), tr.Uniform(-0.2, 0.2), f * h);
    tier.b = Eigen::Vector3d(rad, rad, 0.09 * h + 0.3);
    tier.tint = 0.4;
    if (f > 0.68) tier.vanish_day = site.Day(2);
    site.out.push_back(tier);
  }
  return {base + Eigen::Vector3d(0, 0, 0.82 * h), 3.0};
}

// 3: a rowing boat is pulled up on the bank.
PlacedChange BoatOnTheBank(ChangeSite& site) {
  const double s = site.world.tiny_start() + 68.0;
  const Eigen::Vector3d p = site.ShorePoint(s, 0.8);
  const Eigen::Vector2d t = site.world.main_loop().TangentAt(s);
  Primitive hull;
  hull.shape = Shape::kBox;
  hull.material = Material::kHull;
  hull.a = Eigen::Vector3d(p.x(), p.y(), std::max(p.z(), kMeanWater) + 0.25);
  hull.b = Eigen::Vector3d(2.1, 0.7, 0.3);
  hull.yaw = std::atan2(t.y(), t.x()) + 0.3;
  hull.tint = 0.2;
  hull.appear_day = site.Day(3);
  site.out.push_back(hull);
  Primitive seat = hull;
  seat.material = Material::kWood;
  seat.a.z() += 0.32;
  seat.b = Eigen::Vector3d(0.2, 0.65, 0.04);
  site.out.push_back(seat);
  return {hull.a, 2.5};
}

// 4: the bench on the path goes.
PlacedChange BenchRemoved(ChangeSite& site) {
  const double s = site.world.tiny_start() + 40.0;
  const Eigen::Vector3d p = site.ShorePoint(s, 9.0);
  const Eigen::Vector2d t = site.world.main_loop().TangentAt(s);
  AppendBench(&site.out, p, std::atan2(t.y(), t.x()), 0.9, 0.8, 0.0, site.Day(4));
  return {p + Eigen::Vector3d(0, 0, 0.5), 1.5};
}

// 5: a tree falls into the water (paper §7.1, Fig. 18).
PlacedChange FallenTree(ChangeSite& site) {
  const double s = std::fmod(site.world.tiny_start() + 260.0, site.world.main_loop().length);
  const Eigen::Vector3d base = site.ShorePoint(s, 1.5);
  AppendTree(&site.out, base, 0, 12.0, HashCombine(site.world.seed(), 105), LONG_MIN, site.Day(5));
  const Eigen::Vector2d t = site.world.main_loop().TangentAt(s);
  const Eigen::Vector3d toward_water(-t.y(), t.x(), 0.0);
  const Eigen::Vector3d dir =
      (toward_water * 0.9 + Eigen::Vector3d(t.x(), t.y(), 0) * 0.4).normalized();
  Primitive trunk;
  trunk.shape = Shape::kCylinder;
  trunk.material = Material::kBark;
  trunk.a = base + Eigen::Vector3d(0, 0, 0.2);
  trunk.b = base + dir * 10.0 + Eigen::Vector3d(0, 0, kMeanWater - base.z() - 0.1);
  trunk.radius = 0.28;
  trunk.appear_day = site.Day(5);
  site.out.push_back(trunk);
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector3d from = trunk.a + (trunk.b - trunk.a) * site.rng.Uniform(0.4, 0.95);
    const Eigen::Vector3d to =
        from + Eigen::Vector3d(site.rng.Uniform(-2, 2), site.rng.Uniform(-2, 2),
                               site.rng.Uniform(0.3, 2.0));
    Primitive branch = trunk;
    branch.a = from;
    branch.b = to;
    branch.radius = 0.07;
    site.out.push_back(branch);
  }
  return {base + dir * 5.0, 6.0};
}

// 6: a boat is moored at the island.
PlacedChange BoatAtTheIsland(ChangeSite& site) {
  const double s = site.world.island_loop().length * 0.3;
  const Eigen::Vector2d q = site.world.island_loop().At(s);
  const Eigen::Vector2d t = site.world.island_loop().TangentAt(s);
  const Eigen::Vector2d p = q + Eigen::Vector2d(-t.y(), t.x()) * (site.path_offset - 1.5);
  Primitive hull;
  hull.shape = Shape::kBox;
  hull.material = Material::kHull;
  hull.a = Eigen::Vector3d(p.x(), p.y(), kMeanWater + 0.15);
  hull.b = Eigen::Vector3d(2.4, 0.8, 0.35);
  hull.yaw = std::atan2(t.y(), t.x());
  hull.tint = 0.7;
  hull.appear_day = site.Day(6);
  site.out.push_back(hull);
  return {hull.a, 2.8};
}

// Extra change k (id 7 + k): kind k % 5, at the water's edge or low on the bank where the boat's
// camera sees it under the canopy. The recorded boat on the bank (+68 m) keeps its place.
PlacedChange ExtraChange(ChangeSite& site, int k, int id, const char** kind) {
  double offset = 4.0 + World::kExtraChangeSpacing * k;
  if (std::abs(offset - 68.0) < 4.0) offset += 4.5;
  const double s = std::fmod(site.world.tiny_start() + offset, site.world.main_loop().length);
  const Eigen::Vector2d t = site.world.main_loop().TangentAt(s);
  const double yaw = std::atan2(t.y(), t.x()) + site.rng.Uniform(-0.4, 0.4);
  const long day = site.Day(id);
  const uint64_t seed = HashCombine(site.world.seed(), 200 + id);
  switch (k % 5) {
    case 0: {  // a kayak pulled up at the water's edge
      *kind = "new_object";
      const Eigen::Vector3d p = site.ShorePoint(s, site.rng.Uniform(0.4, 1.0));
      Primitive hull;
      hull.shape = Shape::kBox;
      hull.material = Material::kHull;
      hull.b = Eigen::Vector3d(site.rng.Uniform(1.0, 1.5), site.rng.Uniform(0.35, 0.5),
                               site.rng.Uniform(0.2, 0.3));
      hull.a = Eigen::Vector3d(p.x(), p.y(), std::max(p.z(), kMeanWater) + hull.b.z());
      hull.yaw = yaw;
      hull.tint = site.rng.Uniform();
      hull.appear_day = day;
      site.out.push_back(hull);
      return {hull.a, hull.b.x() + 0.3};
    }
    case 1:    // a shrub on the bank is cut
    case 3: {  // a shrub grows where there was none
      *kind = k % 5 == 1 ? "vegetation_loss" : "vegetation_growth";
      const Eigen::Vector3d p = site.ShorePoint(s, site.rng.Uniform(1.0, 2.0));
      const double h = site.rng.Uniform(2.2, 3.2);
      AppendTree(&site.out, p, 4, h, seed, k % 5 == 3 ? day : LONG_MIN,
                 k % 5 == 1 ? day : LONG_MAX);
      return {p + Eigen::Vector3d(0, 0, 0.4 * h), 0.9 * h};
    }
    case 2: {  // a stack of crates on the bank is taken away
      *kind = "removed_object";
      const Eigen::Vector3d p = site.ShorePoint(s, site.rng.Uniform(1.0, 2.0));
      Primitive crate;
      crate.shape = Shape::kBox;
      crate.material = Material::kWood;
      crate.b = Eigen::Vector3d(0.5, 0.45, 0.4);
      crate.a = p + Eigen::Vector3d(0, 0, 0.35);
      crate.yaw = yaw;
      crate.vanish_day = day;
      site.out.push_back(crate);
      Primitive top = crate;
      top.b = Eigen::Vector3d(0.4, 0.35, 0.3);
      top.a.z() += crate.b.z() + top.b.z();
      top.yaw = yaw + 0.5;
      site.out.push_back(top);
      return {crate.a + Eigen::Vector3d(0, 0, 0.3), 1.0};
    }
    default: {  // a birch at the water falls along the bank
      *kind = "fallen_tree";
      const Eigen::Vector3d base = site.ShorePoint(s, site.rng.Uniform(1.0, 1.8));
      const double h = site.rng.Uniform(6.0, 8.0);
      AppendTree(&site.out, base, 2, h, seed, LONG_MIN, day);
      const Eigen::Vector3d along(t.x(), t.y(), 0.0);
      Primitive trunk;
      trunk.shape = Shape::kCylinder;
      trunk.material = Material::kBirchBark;
      trunk.a = base + Eigen::Vector3d(0, 0, 0.15);
      trunk.b = base + along * (0.8 * h) + Eigen::Vector3d(0, 0, 0.1);
      trunk.radius = 0.14;
      trunk.appear_day = day;
      site.out.push_back(trunk);
      return {(trunk.a + trunk.b) / 2 + Eigen::Vector3d(0, 0, 0.8), 0.45 * h};
    }
  }
}

struct RecordedChange {
  int id;
  const char* kind;
  PlacedChange (*build)(ChangeSite&);
};

constexpr RecordedChange kRecordedChanges[] = {
    {1, "cut_branch", CutBranch},     {2, "removed_treetop", RemovedTreetop},
    {3, "new_object", BoatOnTheBank}, {4, "removed_object", BenchRemoved},
    {5, "fallen_tree", FallenTree},   {6, "new_object", BoatAtTheIsland}};
static_assert(std::size(kRecordedChanges) == World::kNumChanges);

}  // namespace

void World::PlaceChanges() {
  Rng rng(HashCombine(options_.seed, 5));
  for (const RecordedChange& change : kRecordedChanges) {
    ChangeSite site{*this, options_.path_offset, options_.change_days, rng, {}};
    const PlacedChange placed = change.build(site);
    for (const Primitive& p : site.out) Add(p);
    WorldChange c;
    c.id = change.id;
    c.kind = change.kind;
    c.position = placed.position;
    c.radius = placed.radius;
    c.day = site.Day(change.id);
    changes_.push_back(c);
  }
  Rng extra_rng(HashCombine(options_.seed, 6));
  for (int k = 0; k < options_.extra_changes; ++k) {
    ChangeSite site{*this, options_.path_offset, options_.change_days, extra_rng, {}};
    WorldChange c;
    c.id = kNumChanges + 1 + k;
    const char* kind = "";
    const PlacedChange placed = ExtraChange(site, k, c.id, &kind);
    for (const Primitive& p : site.out) Add(p);
    c.kind = kind;
    c.position = placed.position;
    c.radius = placed.radius;
    c.day = site.Day(c.id);
    changes_.push_back(c);
  }
}

}  // namespace rivage::sim
