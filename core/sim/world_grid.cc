// The world's spatial grid (world.h): 1 m cells of terrain heights and primitive lists in
// 8 x 8 blocks, built once, and the traversal that takes each ray through them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>

#include "core/sim/world.h"

namespace rivage::sim {
namespace {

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
