#pragma once

#include <Eigen/Core>

#include "core/sim/season.h"
#include "core/sim/world.h"

namespace rivage::sim {

// Colours of the world's surfaces, water and sky (linear RGB) for one appearance. Textures
// are functions of the world point, so a place looks the same on every date except for
// what the season, the light and the recorded changes alter.
class Shader {
 public:
  Shader(const World& world, const Appearance& appearance, bool shadows, double shadow_distance);

  // Lit colour of a surface hit seen along `dir`; `footprint` is the pixel's size there
  // (metres), which limits texture detail.
  Eigen::Vector3d Surface(const Hit& hit, const Eigen::Vector3d& dir, double footprint,
                          bool cast_shadows) const;
  // The water surface at `point` seen along `dir`: ripples, reflection, sun glare. With
  // `trace`, the reflected ray is traced (else `reuse`, if given, is the reflected colour,
  // else the sky); the reflected colour goes to `reflected` when not null.
  Eigen::Vector3d Water(const World& world, const Eigen::Vector3d& point,
                        const Eigen::Vector3d& dir, double time_s, double footprint, bool trace,
                        const Eigen::Vector3d* reuse, Eigen::Vector3d* reflected) const;
  Eigen::Vector3d Sky(const Eigen::Vector3d& dir) const;
  // Aerial perspective: distant things fade towards the horizon's colour.
  Eigen::Vector3d Haze(const Eigen::Vector3d& colour, double distance) const;
  // Camera exposure for the day's light (the real camera adjusts to it too).
  double Exposure() const;

 private:
  Eigen::Vector3d Albedo(const Hit& hit, double footprint) const;

  const World& world_;
  const Appearance& app_;
  bool shadows_;
  double shadow_distance_;
  uint64_t seed_;
};

}  // namespace rivage::sim
