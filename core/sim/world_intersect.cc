// Ray intersections of the world's pieces (world.h): ellipsoids, cylinders, boxes and the
// terrain's triangles, and what makes foliage present or see-through for an appearance.
#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "core/sim/random.h"
#include "core/sim/world.h"

namespace rivage::sim {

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

}  // namespace rivage::sim
