#include "core/sim/trajectory.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/rigid3.h"
#include "core/geometry/symphony_pose.h"
#include "core/sim/random.h"
#include "core/util/error.h"

namespace rivage::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

// First-order Gauss-Markov process sampled every kStateStep.
class GaussMarkov {
 public:
  GaussMarkov(double sigma, double correlation_s, Rng* rng)
      : a_(std::exp(-kStateStep / correlation_s)),
        b_(sigma * std::sqrt(1 - a_ * a_)),
        rng_(rng),
        value_(sigma * rng->Normal()) {}
  double Next() {
    value_ = a_ * value_ + b_ * rng_->Normal();
    return value_;
  }

 private:
  double a_, b_;
  Rng* rng_;
  double value_;
};

// A smooth random wander: a few sinusoids of random periods around `period_s` (a planner's
// cross-track error and the hull's yaw are smooth, unlike sensor noise).
class SmoothWander {
 public:
  SmoothWander(double sigma, double period_s, Rng* rng) {
    for (int k = 0; k < kTerms; ++k) {
      omega_[k] = 2 * M_PI / (period_s * rng->Uniform(0.5, 1.6));
      phase_[k] = rng->Uniform(0, 2 * M_PI);
    }
    amplitude_ = sigma * std::sqrt(2.0 / kTerms);
  }
  double At(double t) const {
    double v = 0;
    for (int k = 0; k < kTerms; ++k) v += std::sin(omega_[k] * t + phase_[k]);
    return amplitude_ * v;
  }

 private:
  static constexpr int kTerms = 4;
  double omega_[kTerms], phase_[kTerms], amplitude_;
};

struct PathSample {
  Eigen::Vector2d p;
  double side;  // +1 looking starboard (main shore), -1 port (island), 0 transit
};

}  // namespace

void TrajectoryOptions::Check() const {
  RIVAGE_CHECK(speed > 0.05 && speed < 5, "TrajectoryOptions.speed must be in (0.05, 5) m/s");
  RIVAGE_CHECK(lateral_sigma >= 0 && yaw_sigma_deg >= 0, "TrajectoryOptions: sigmas must be >= 0");
  RIVAGE_CHECK(lateral_correlation_s > 0 && yaw_correlation_s > 0,
               "TrajectoryOptions: correlation times must be > 0");
  RIVAGE_CHECK(manoeuvres >= 0 && manoeuvre_duration_s > 0,
               "TrajectoryOptions: bad manoeuvre settings");
  RIVAGE_CHECK(pan_transition_s > 0, "TrajectoryOptions.pan_transition_s must be > 0");
}

void SensorNoiseOptions::Check() const {
  RIVAGE_CHECK(gps_sigma >= 0 && compass_sigma_deg >= 0 && imu_noise_deg_s >= 0,
               "SensorNoiseOptions: sigmas must be >= 0");
  RIVAGE_CHECK(gps_correlation_s > 0 && compass_correlation_s > 0 && compass_turn_lag_s > 0,
               "SensorNoiseOptions: correlation times must be > 0");
  RIVAGE_CHECK(
      gps_bias_min <= gps_bias_max && gps_bias_min_s <= gps_bias_max_s && gps_bias_min_s > 0,
      "SensorNoiseOptions: bias ranges must be ordered");
  RIVAGE_CHECK(gps_bias_per_minute >= 0 && compass_max_deg >= 0,
               "SensorNoiseOptions: rates must be >= 0");
}

std::vector<BoatState> SimulateBoat(const std::vector<RouteLeg>& legs,
                                    const TrajectoryOptions& options, uint64_t seed) {
  options.Check();
  RIVAGE_CHECK(!legs.empty(), "SimulateBoat: no route");
  // The nominal track as samples 0.5 m apart, each with the side the camera looks at.
  std::vector<PathSample> track;
  for (size_t k = 0; k < legs.size(); ++k) {
    const RouteLeg& leg = legs[k];
    const double side = leg.loop->shore_on_right ? 1.0 : -1.0;
    if (k > 0) {  // straight transit from the previous leg's end
      const Eigen::Vector2d a = track.back().p, b = leg.loop->At(leg.s_begin);
      const int n = static_cast<int>((b - a).norm() / 0.5);
      for (int i = 1; i < n; ++i)
        track.push_back({a + (b - a) * (static_cast<double>(i) / n), 0.0});
    }
    for (double s = leg.s_begin; s <= leg.s_end; s += 0.5) track.push_back({leg.loop->At(s), side});
  }
  const double length = 0.5 * (track.size() - 1);
  auto at = [&](double s) {
    s = std::clamp(s, 0.0, length);
    const size_t i = std::min(track.size() - 2, static_cast<size_t>(s / 0.5));
    const double w = s / 0.5 - i;
    return Eigen::Vector2d(track[i].p * (1 - w) + track[i + 1].p * w);
  };
  auto side_at = [&](double s) {
    return track[std::min(track.size() - 1, static_cast<size_t>(std::max(0.0, s) / 0.5))].side;
  };

  Rng rng(HashCombine(seed, 0xB0A7));
  const SmoothWander lateral(options.lateral_sigma, options.lateral_correlation_s, &rng);
  const SmoothWander wobble(options.yaw_sigma_deg * kDeg, options.yaw_correlation_s, &rng);
  const double duration = length / options.speed;
  std::vector<double> manoeuvre_t;
  for (int m = 0; m < options.manoeuvres; ++m)
    manoeuvre_t.push_back(duration * (m + rng.Uniform(0.3, 0.7)) / options.manoeuvres);

  const int n = static_cast<int>(duration / kStateStep) + 1;
  std::vector<BoatState> states(n);
  std::vector<double> offsets(n);
  double pan = side_at(0) >= 0 ? kSymphonyPanStarboard : -kSymphonyPanStarboard;
  const double pan_rate = 2 * kSymphonyPanStarboard / options.pan_transition_s * kStateStep;
  for (int i = 0; i < n; ++i) {
    const double t = i * kStateStep;
    double e = lateral.At(t);
    for (double tm : manoeuvre_t) {
      const double u = (t - tm) / options.manoeuvre_duration_s + 0.5;
      if (u > 0 && u < 1) e += options.manoeuvre_offset * std::pow(std::sin(M_PI * u), 2);
    }
    offsets[i] = e;
    const double s = options.speed * t;
    const double side = side_at(s);
    // The camera turns to the next leg's side as soon as the transit starts.
    double target = side > 0 ? kSymphonyPanStarboard : side < 0 ? -kSymphonyPanStarboard : pan;
    if (side == 0) {
      for (double ahead = s; ahead <= length; ahead += 0.5)
        if (side_at(ahead) != 0) {
          target = side_at(ahead) > 0 ? kSymphonyPanStarboard : -kSymphonyPanStarboard;
          break;
        }
    }
    pan += std::clamp(target - pan, -pan_rate, pan_rate);
    BoatState& b = states[i];
    b.t = t;
    b.pan = pan;
    b.tilt = kSymphonyTilt;
    const Eigen::Vector2d tangent = (at(s + 1.0) - at(s - 1.0)).normalized();
    // Positive offsets go towards open water: left of the track when the shore is starboard.
    const double away = side_at(s) < 0 ? -1.0 : 1.0;
    const Eigen::Vector2d left(-tangent.y(), tangent.x());
    const Eigen::Vector2d p = at(s) + left * (away * e);
    b.x = p.x();
    b.y = p.y();
  }
  std::vector<double> course(n);
  for (int i = 0; i < n; ++i) {
    const int i0 = std::max(0, i - 5), i1 = std::min(n - 1, i + 5);  // +-0.5 s
    const double dx = states[i1].x - states[i0].x, dy = states[i1].y - states[i0].y;
    course[i] = std::atan2(dy, dx);
    states[i].yaw = WrapAngle(course[i] + wobble.At(states[i].t));
  }
  for (int i = 0; i < n; ++i) {
    const int i0 = std::max(0, i - 1), i1 = std::min(n - 1, i + 1);
    const double dt = (i1 - i0) * kStateStep;
    states[i].omega = i1 > i0 ? WrapAngle(states[i1].yaw - states[i0].yaw) / dt : 0.0;
    states[i].course_rate = i1 > i0 ? WrapAngle(course[i1] - course[i0]) / dt : 0.0;
  }
  return states;
}

std::vector<Measurement> SimulateSensors(const std::vector<BoatState>& states,
                                         const SensorNoiseOptions& options, uint64_t seed) {
  options.Check();
  Rng rng(HashCombine(seed, 0x5E45));
  GaussMarkov gps_x(options.gps_sigma, options.gps_correlation_s, &rng);
  GaussMarkov gps_y(options.gps_sigma, options.gps_correlation_s, &rng);
  GaussMarkov compass(options.compass_sigma_deg * kDeg, options.compass_correlation_s, &rng);
  const double bias =
      (rng.Chance(0.5) ? 1.0 : -1.0) * options.imu_bias_deg_s * kDeg * rng.Uniform(0.6, 1.0);
  // Biased GPS stretches: a Poisson process of windows with a fixed offset each.
  struct Stretch {
    double begin, end;
    Eigen::Vector2d offset;
  };
  std::vector<Stretch> stretches;
  const double duration = states.empty() ? 0.0 : states.back().t;
  if (options.gps_bias_per_minute > 0) {
    double t = -std::log(1.0 - rng.Uniform()) * 60.0 / options.gps_bias_per_minute;
    while (t < duration) {
      const double len = rng.Uniform(options.gps_bias_min_s, options.gps_bias_max_s);
      const double angle = rng.Uniform(0, 2 * M_PI);
      const double magnitude = rng.Uniform(options.gps_bias_min, options.gps_bias_max);
      stretches.push_back(
          {t, t + len, magnitude * Eigen::Vector2d(std::cos(angle), std::sin(angle))});
      t += len - std::log(1.0 - rng.Uniform()) * 60.0 / options.gps_bias_per_minute;
    }
  }
  std::vector<Measurement> out(states.size());
  double turn_lowpass = 0.0;
  const double lp = 1.0 - std::exp(-kStateStep / options.compass_turn_lag_s);
  const double max_turn = options.compass_max_deg * kDeg;
  for (size_t i = 0; i < states.size(); ++i) {
    const BoatState& s = states[i];
    Eigen::Vector2d p(s.x + gps_x.Next(), s.y + gps_y.Next());
    for (const Stretch& st : stretches) {
      if (s.t < st.begin || s.t > st.end) continue;
      const double ramp =
          std::min({1.0, (s.t - st.begin) / 2.0, (st.end - s.t) / 2.0});  // 2 s ramps
      p += st.offset * ramp;
    }
    // The hull's wobble about the track (waves, wind) draws no extra motor current; the
    // controller's turns do.
    turn_lowpass += lp * (s.course_rate - turn_lowpass);
    const double turn_error = options.compass_turn_gain_s * turn_lowpass;
    Measurement& m = out[i];
    m.x = p.x();
    m.y = p.y();
    m.theta = WrapAngle(s.yaw + std::clamp(compass.Next() + turn_error, -max_turn, max_turn));
    m.omega = s.omega + bias + options.imu_noise_deg_s * kDeg * rng.Normal();
  }
  return out;
}

}  // namespace rivage::sim
