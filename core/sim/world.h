#pragma once

#include <climits>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/sim/season.h"

namespace rivage::sim {

// The simulated lake (docs/simulator.md): a lake of about 400 m x 200 m with an island of
// about 80 m, banks, trees, shrubs, reeds, boulders, a path, buildings, benches. Built from a
// seed alone (plus the days of its changes), so any tool can rebuild the world of a survey.

enum class Shape : uint8_t { kEllipsoid, kCylinder, kBox };

enum class Material : uint8_t {
  kTerrain,
  kBark,
  kBirchBark,
  kLeaves,   // deciduous: absent in winter, coloured by the season
  kNeedles,  // evergreen
  kShrub,    // deciduous shrub foliage
  kReeds,
  kStone,
  kBrick,  // walls with windows
  kRoof,
  kWood,  // benches, jetty
  kHull,  // boats
};

// One piece of geometry. Ellipsoid: centre a, radii b. Cylinder: axis from a to b, `radius`,
// capped. Box: centre a, half extents b, rotated by `yaw` about the vertical.
struct Primitive {
  Shape shape = Shape::kEllipsoid;
  Material material = Material::kStone;
  bool flowering = false;  // blossoms in spring
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Ones();
  double radius = 0.0;
  double yaw = 0.0;
  double u = 0.0;              // per-primitive random in [0, 1): leaf-out order, colour variation
  double tint = 0.0;           // per-object random in [0, 1): colour variation
  long appear_day = LONG_MIN;  // in the world on days [appear_day, vanish_day)
  long vanish_day = LONG_MAX;
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero(),
                  box_max = Eigen::Vector3d::Zero();  // for the grid
  // Derived when added to the world: boxes' cos/sin(yaw), ellipsoids' 1 / radii.
  double cos_yaw = 1.0, sin_yaw = 0.0;
  Eigen::Vector3d inv_radii = Eigen::Vector3d::Ones();
};

// A recorded edit of the world (ground truth for change detection).
struct WorldChange {
  int id = 0;
  std::string kind;  // cut_branch, removed_treetop, new_object, removed_object, fallen_tree
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius = 0.0;
  long day = LONG_MAX;  // from this day on the change is in the world
};

// A closed boat path around a shore, at a fixed distance from it, sampled by arc length.
struct Loop {
  std::vector<Eigen::Vector2d> points;  // 0.5 m apart
  double length = 0.0;
  bool shore_on_right = true;  // main shore: clockwise (starboard); island: counter-clockwise
  // Position and unit tangent (direction of travel) at arc length s (wraps around).
  Eigen::Vector2d At(double s) const;
  Eigen::Vector2d TangentAt(double s) const;
};

struct WorldOptions {
  uint64_t seed = 1;
  // Day (since 1970-01-01) of each of the world's changes, in id order (ids 1, 2, ...); a
  // change without a day never happens. kNumChanges changes exist.
  std::vector<long> change_days;
  // Distance of the boat paths from the shore, metres (the boat's planner keeps ~10 m).
  double path_offset = 10.0;
  // More changes planted on the main shore for measuring change detection (ids 7, 8, ...,
  // after the six recorded ones; their days follow change_days too): one every
  // kExtraChangeSpacing metres from the tiny preset's stretch on, at the water's edge or on
  // the bank, five kinds in turn (object added, shrub gone, object removed, shrub grown, tree
  // fallen). 0 (the default) leaves the world exactly as before.
  int extra_changes = 0;
  void Check() const;
};

struct Hit {
  double t = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  int primitive = -1;  // -1: terrain
  Material material = Material::kTerrain;
  Eigen::Vector3d local = Eigen::Vector3d::Zero();  // boxes: hit point in box coordinates
};

// Built in world.cc (shores, paths, terrain), world_authoring.cc (vegetation, structures),
// world_changes.cc (the recorded changes); rays go through world_grid.cc and world_intersect.cc.
class World {
 public:
  static constexpr int kNumChanges = 6;  // the recorded changes, without the extra ones
  static constexpr int kMaxExtraChanges = 100;
  static constexpr double kExtraChangeSpacing = 9.0;  // metres along the main boat path

  explicit World(const WorldOptions& options);

  // Nearest surface along origin + t * direction for t in (t_min, t_max); direction unit.
  bool Intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_min,
                 double t_max, const Appearance& appearance, Hit* hit) const;
  // Whether anything lies along the segment (for shadows).
  bool Occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                const Appearance& appearance) const;

  // Signed horizontal distance to the nearest shore, metres: positive on land.
  double LandDistance(double x, double y) const;
  double TerrainHeight(double x, double y) const;
  // Whether the terrain point is on the gravel path, a beach, or grass (for shading).
  bool OnPath(double x, double y) const;
  double BeachAmount(double x, double y) const;
  // The three above, interpolated from the grid's corners (cheap, for shading).
  struct TerrainSample {
    double land_distance, beach, path;
  };
  TerrainSample TerrainAt(double x, double y) const;

  const Loop& main_loop() const { return main_loop_; }
  const Loop& island_loop() const { return island_loop_; }
  // Arc length on main_loop() where the "tiny" preset's stretch of shore starts.
  double tiny_start() const { return tiny_start_; }
  // Every change: the six recorded ones, then WorldOptions::extra_changes more.
  const std::vector<WorldChange>& changes() const { return changes_; }
  const std::vector<Primitive>& primitives() const { return primitives_; }
  uint64_t seed() const { return options_.seed; }
  Eigen::Vector2d lake_centre() const { return lake_centre_; }

  // Whether a primitive is part of the world for this appearance (date, foliage).
  bool Present(const Primitive& p, const Appearance& appearance) const;
  // Whether a foliage surface point is a gap between leaves (see-through).
  // `edge` in [0, 1] grows towards the blob's silhouette, where foliage thins out.
  bool LeafGap(const Primitive& p, const Eigen::Vector3d& point, const Appearance& appearance,
               double edge = 0.0) const;

 private:
  struct ShoreCurve {
    Eigen::Vector2d centre;
    double a, b;  // ellipse semi-axes
    double harmonic_amp[6], harmonic_phase[6];
    double Radius(double angle) const;
    // Signed distance to the curve, positive outside, approximately (radial, slope-corrected).
    double Outside(double x, double y) const;
  };

  double TerrainAll(double x, double y, double* land, double* beach, bool* path) const;
  void BuildShores();
  void BuildTerrain();
  void BuildLoops();
  void PlaceVegetation();
  void PlaceStructures();
  void PlaceChanges();
  void BuildGrid();
  int Add(const Primitive& p);
  void AddTree(const Eigen::Vector3d& base, int kind, double height, uint64_t seed, long appear,
               long vanish);
  Loop MakeLoop(const ShoreCurve& curve, bool main) const;
  bool IntersectPrimitive(int index, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                          double t_min, double t_max, const Appearance& app, Hit* hit) const;
  bool IntersectTerrainCell(int cx, int cy, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                            double t_min, double t_max, Hit* hit) const;
  template <bool kAnyHit>
  bool Trace(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min, double t_max,
             const Appearance& app, Hit* hit) const;

  WorldOptions options_;
  ShoreCurve main_shore_, island_shore_;
  Loop main_loop_, island_loop_;
  double tiny_start_ = 0.0;
  Eigen::Vector2d lake_centre_;
  std::vector<Primitive> primitives_;
  std::vector<WorldChange> changes_;

  // Uniform grid over the scene: 1 m cells with terrain corner heights and primitive lists,
  // grouped in 8 x 8 blocks whose maximum height lets rays skip empty air quickly.
  static constexpr double kCell = 1.0;
  static constexpr int kBlock = 8;
  Eigen::Vector2d grid_min_;
  int nx_ = 0, ny_ = 0, bx_ = 0, by_ = 0;
  std::vector<float> heights_;                       // (nx_ + 1) * (ny_ + 1) corners
  std::vector<float> land_distance_, beach_, path_;  // per corner, for shading
  std::vector<float> cell_max_z_;                    // nx_ * ny_: terrain and primitives
  std::vector<float> terrain_max_z_;                 // nx_ * ny_: terrain only
  std::vector<float> block_max_z_;
  std::vector<uint32_t> cell_start_;  // CSR: nx_ * ny_ + 1
  struct CellItem {
    uint32_t id;
    float z_min, z_max;  // the primitive's height range: most rays pass above or below
  };
  std::vector<CellItem> cell_items_;
  double max_z_ = 0.0;
};

}  // namespace rivage::sim
