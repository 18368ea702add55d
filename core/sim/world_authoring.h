#pragma once

// Scene authoring of the simulated world (world.h), shared by world_authoring.cc and
// world_changes.cc: small factories that append an object's primitives in a fixed order (a world
// is rebuilt from its seed alone, so the order and the random draws are part of its output).

#include <climits>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/sim/world.h"

namespace rivage::sim {

constexpr double kMeanWater = -0.9;  // the camera rides about 0.9 m above the water

// Kind 0 broadleaf, 1 conifer, 2 birch, 3 willow, 4 shrub; in the world on days [appear, vanish).
void AppendTree(std::vector<Primitive>* out, const Eigen::Vector3d& base, int kind, double height,
                uint64_t seed, long appear, long vanish);
// Brick walls, a roof and a narrower upper storey, square to `yaw`, standing at height z0.
void AppendBuilding(std::vector<Primitive>* out, const Eigen::Vector2d& p, double z0, double yaw,
                    double len, double wid, double h, double tint);
// A bench standing at `ground`, along `yaw`, its back to starboard: seat, back and two legs
// `leg_offset` from its middle.
void AppendBench(std::vector<Primitive>* out, const Eigen::Vector3d& ground, double yaw,
                 double half_length, double leg_offset, double tint, long vanish_day = LONG_MAX);

}  // namespace rivage::sim
