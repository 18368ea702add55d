#include "core/slam/synthetic_survey.h"

#include <cmath>
#include <random>

#include "core/geometry/symphony_pose.h"

namespace rivage::slam::synthetic {

SyntheticSurvey MakeSyntheticSurvey(const SyntheticSurveyOptions& o) {
  SyntheticSurvey s;
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  // True trajectory: eastwards along y = 0 with a gentle weave, shore to starboard (south).
  const double pan = kSymphonyPanStarboard, tilt = kSymphonyTilt;
  double x = 0.0, y = 0.0;
  for (int i = 0; i < o.frames; ++i) {
    const double t = i * o.dt;
    const double yaw = 0.08 * std::sin(t / 15.0);
    const double yaw_rate = 0.08 / 15.0 * std::cos(t / 15.0);
    BoatState state;
    state.pose[0] = x;
    state.pose[1] = y;
    state.pose[5] = yaw;
    state.velocity[0] = o.speed;
    state.velocity[5] = yaw_rate;
    s.truth_states.push_back(state);
    s.truth.push_back({i, x, y, yaw});
    // Integrate at the mid-interval heading, as the motion model does.
    const double mid_yaw = yaw + 0.5 * yaw_rate * o.dt;
    x += o.speed * o.dt * std::cos(mid_yaw);
    y += o.speed * o.dt * std::sin(mid_yaw);
  }
  const double length = x;

  // Shore: points 9-16 m south of the track, up to 5 m high; one in five is a building 40-60 m
  // back; a few reflections below the water (mirror images of shore points).
  for (int k = 0; k < o.points; ++k) {
    const double px = -15.0 + (length + 30.0) * uniform(rng);
    Eigen::Vector3d p;
    if (k % 5 == 0) {
      p = {px, -40.0 - 20.0 * uniform(rng), 8.0 * uniform(rng)};
    } else {
      p = {px, -9.0 - 7.0 * uniform(rng), -0.3 + 5.0 * uniform(rng)};
    }
    if (k % 17 == 0) p.z() = -1.0 - p.z() * 0.5;  // a reflection
    s.points.push_back(p);
  }

  // Sensors.
  const double a = std::exp(-o.dt / o.gps_correlation_s);
  const double b = std::sqrt(1.0 - a * a) * o.gps_sigma;
  double ex = o.gps_sigma * normal(rng), ey = o.gps_sigma * normal(rng);
  const double deg = M_PI / 180.0;
  const double gyro_bias = 0.5 * deg;
  for (int i = 0; i < o.frames; ++i) {
    ex = a * ex + b * normal(rng);
    ey = a * ey + b * normal(rng);
    const BoatState& truth = s.truth_states[i];
    SlamFrame f;
    f.frame_index = i;
    f.seq = i;
    f.t = i * o.dt;
    f.gps_x = truth.pose[0] + ex;
    f.gps_y = truth.pose[1] + ey;
    const double t = f.t;
    if (o.sensor_outliers && t >= 0.3 * o.frames * o.dt && t < 0.3 * o.frames * o.dt + 20.0) {
      f.gps_x += 1.2;  // a biased stretch
    }
    f.compass_yaw = WrapAngle(truth.pose[5] + o.compass_sigma_deg * deg * normal(rng));
    if (o.sensor_outliers && t >= 0.6 * o.frames * o.dt && t < 0.6 * o.frames * o.dt + 10.0) {
      f.compass_yaw += 8.0 * deg;  // a deviation during a manoeuvre
    }
    f.imu_yaw_rate = truth.velocity[5] + gyro_bias + 1.0 * deg * normal(rng);
    f.pan = pan;
    f.tilt = tilt;
    s.frames.push_back(f);
  }

  // Tracks: each point's visible runs, cut at max_track_length, with pixel noise.
  track_t next_id = 0;
  for (const Eigen::Vector3d& p : s.points) {
    FeatureTrack track;
    auto flush = [&]() {
      if (track.observations.size() >= 2) {
        track.id = next_id++;
        s.tracks.push_back(track);
      }
      track.observations.clear();
    };
    for (int i = 0; i < o.frames; ++i) {
      const Rigid3d world_from_camera = WorldFromCamera(s.truth_states[i], pan, tilt);
      Eigen::Vector2d pixel;
      const bool seen = s.camera.Project(world_from_camera.Inverse() * p, &pixel) &&
                        s.camera.InImage(pixel, 10.0);
      if (!seen) {
        flush();
        continue;
      }
      pixel += o.pixel_noise * Eigen::Vector2d(normal(rng), normal(rng));
      track.observations.push_back({i, pixel});
      if (static_cast<int>(track.observations.size()) >= o.max_track_length) flush();
    }
    flush();
  }
  return s;
}

}  // namespace rivage::slam::synthetic
