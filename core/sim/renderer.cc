#include "core/sim/renderer.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/sim/materials.h"
#include "core/util/error.h"

namespace rivage::sim {
namespace {

using Vec3 = Eigen::Vector3d;

// Runs row(y) for every row, rows interleaved over threads: the result is the same for
// any thread count because each pixel depends on its own inputs only.
template <typename Row>
void ForEachRow(int height, int threads, Row row) {
  threads = std::max(1, std::min(threads, height));
  if (threads == 1) {
    for (int y = 0; y < height; ++y) row(y);
    return;
  }
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k)
    pool.emplace_back([&, k]() {
      for (int y = k; y < height; y += threads) row(y);
    });
  for (std::thread& t : pool) t.join();
}

// Linear radiance (after exposure) to display bytes: a filmic shoulder so that glare and sky
// saturate softly, then gamma 2.2. Tabulated: pow per channel is a noticeable cost.
class ToneCurve {
 public:
  static constexpr int kSize = 4096;
  static constexpr double kMax = 2.0;
  ToneCurve() {
    for (int i = 0; i < kSize; ++i) {
      const double v = kMax * i / (kSize - 1);
      const double mapped = v < 0.8 ? v : 0.8 + 0.2 * (1.0 - std::exp(-(v - 0.8) / 0.2));
      table_[i] = static_cast<uint8_t>(
          std::clamp(std::lround(std::pow(mapped, 1.0 / 2.2) * 255.0), 0L, 255L));
    }
  }
  uint8_t operator()(double v) const {
    const int i = static_cast<int>(std::clamp(v, 0.0, kMax) * ((kSize - 1) / kMax) + 0.5);
    return table_[i];
  }

 private:
  uint8_t table_[kSize];
};

}  // namespace

void RenderOptions::Check() const {
  RIVAGE_CHECK(threads >= 1 && threads <= 256, "RenderOptions.threads must be in [1, 256]");
  RIVAGE_CHECK(shadow_distance > 0, "RenderOptions.shadow_distance must be positive");
}

CameraRays::CameraRays(const CameraModel& camera) : width_(camera.width), height_(camera.height) {
  rays_.resize(static_cast<size_t>(width_) * height_);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      rays_[static_cast<size_t>(y) * width_ + x] = camera.Unproject({x, y});
}

namespace {

// Distance along the unit ray `dir` to the water plane z = water_z; infinite when the ray
// does not go down. The same for colour and depth, so depth matches what is drawn.
double WaterDistance(const Vec3& origin, const Vec3& dir, double water_z) {
  return dir.z() < -1e-9 ? (water_z - origin.z()) / dir.z()
                         : std::numeric_limits<double>::infinity();
}

// One pixel's camera ray, cast the same way for colour and for depth: its world direction,
// the distance to the water plane, and the first surface before the water, whose depth is
// measured along the optical axis (0 where the ray meets no surface).
struct PixelRay {
  Vec3 dir;
  double t_water = 0.0;
  bool on_surface = false;
  Hit hit;
  float depth = 0.0f;
};

PixelRay CastPixelRay(const World& world, const Appearance& app, const CameraRays& rays,
                      const Eigen::Matrix3d& rotation, const Vec3& origin, int x, int y) {
  const Vec3& ray = rays.At(x, y);
  const double ray_norm = ray.norm();
  PixelRay r;
  r.dir = rotation * (ray / ray_norm);
  r.t_water = WaterDistance(origin, r.dir, app.water_level_z);
  r.on_surface = world.Intersect(origin, r.dir, 1e-3, std::min(r.t_water, 2000.0), app, &r.hit);
  if (r.on_surface) r.depth = static_cast<float>(r.hit.t / ray_norm);
  return r;
}

}  // namespace

void RenderFrame(const World& world, const Appearance& app, const CameraRays& rays,
                 const Rigid3d& world_from_camera, double time_s, const RenderOptions& options,
                 RenderedFrame* out) {
  options.Check();
  const int w = rays.width(), h = rays.height();
  out->image.create(h, w, CV_8UC3);
  out->depth.create(h, w, CV_32F);
  const Eigen::Matrix3d rotation = world_from_camera.RotationMatrix();
  const Vec3 origin = world_from_camera.translation;
  // The focal length in pixels sets how much texture detail a pixel can show.
  const double pixel_angle = (rays.At(w / 2 + 1, h / 2) - rays.At(w / 2, h / 2)).norm();
  const Shader shader(world, app, options.shadows, options.shadow_distance);
  const double exposure = shader.Exposure();
  static const ToneCurve tone;
  ForEachRow(h, options.threads, [&](int y) {
    uint8_t* pixel = out->image.ptr<uint8_t>(y);
    float* depth = out->depth.ptr<float>(y);
    const double ny = (y - 0.5 * h) / (0.5 * h);
    Vec3 reflection = Vec3::Zero();
    bool have_reflection = false;
    for (int x = 0; x < w; ++x) {
      const PixelRay r = CastPixelRay(world, app, rays, rotation, origin, x, y);
      const Vec3& dir = r.dir;
      const double t_water = r.t_water;
      const float z = r.depth;
      Vec3 colour;
      if (r.on_surface) {
        colour = shader.Surface(r.hit, dir, r.hit.t * pixel_angle, true);
        colour = shader.Haze(colour, r.hit.t);
      } else if (std::isfinite(t_water)) {
        // Reflections are traced on even columns and shared with the odd one beside: the
        // ripples hide the difference and it halves the cost of the water.
        const bool trace = options.reflections && (x % 2 == 0 || !have_reflection);
        colour =
            shader.Water(world, origin + dir * t_water, dir, time_s, t_water * pixel_angle, trace,
                         have_reflection && !trace ? &reflection : nullptr, &reflection);
        have_reflection = trace;
        colour = shader.Haze(colour, t_water);
      } else {
        colour = shader.Sky(dir);
      }
      if (!std::isfinite(t_water) || z > 0) have_reflection = false;
      // Lens vignetting: a fixed falloff to the corners, as the real camera has.
      const double nx = (x - 0.5 * w) / (0.5 * w);
      const double vignette = 1.0 - 0.22 * (nx * nx + ny * ny) * 0.5;
      colour *= exposure * vignette;
      pixel[3 * x + 0] = tone(colour.z());
      pixel[3 * x + 1] = tone(colour.y());
      pixel[3 * x + 2] = tone(colour.x());
      depth[x] = z;
    }
  });
}

cv::Mat RenderDepth(const World& world, const Appearance& app, const CameraRays& rays,
                    const Rigid3d& world_from_camera, int threads) {
  const int w = rays.width(), h = rays.height();
  cv::Mat depth(h, w, CV_32F);
  const Eigen::Matrix3d rotation = world_from_camera.RotationMatrix();
  const Vec3 origin = world_from_camera.translation;
  ForEachRow(h, threads, [&](int y) {
    float* row = depth.ptr<float>(y);
    for (int x = 0; x < w; ++x)
      row[x] = CastPixelRay(world, app, rays, rotation, origin, x, y).depth;
  });
  return depth;
}

}  // namespace rivage::sim
