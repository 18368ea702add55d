#pragma once

#include <cstdint>
#include <vector>

#include "core/sim/world.h"

namespace rivage::sim {

// The boat's true state at one instant. Angles in radians, ENU yaw, Symphony pan/tilt.
struct BoatState {
  double t = 0.0;  // seconds since the survey's start
  double x = 0.0, y = 0.0, yaw = 0.0, omega = 0.0, pan = 0.0, tilt = 0.0;
  // Rate of turn of the course over ground (rad/s): what the path controller steers, i.e.
  // the hull's yaw rate without its wobble about the track.
  double course_rate = 0.0;
};

// What the boat's sensors report for a state (image_auxilliary.csv's x, y, theta, omega).
struct Measurement {
  double x = 0.0, y = 0.0, theta = 0.0, omega = 0.0;
};

// A stretch of a loop the boat follows: arc lengths s_begin < s_end (may pass the loop's
// length: it wraps). The camera looks at the loop's shore (starboard for the main shore,
// port for the island).
struct RouteLeg {
  const Loop* loop = nullptr;
  double s_begin = 0.0, s_end = 0.0;
};

struct TrajectoryOptions {
  double speed = 0.4;                   // m/s along the path (the paper's boat)
  double lateral_sigma = 0.4;           // m, the planner's cross-track wander (smooth)...
  double lateral_correlation_s = 40.0;  // ...with periods around this
  double yaw_sigma_deg = 1.5;           // heading wobble about the track (smooth)...
  double yaw_correlation_s = 8.0;       // ...with periods around this
  int manoeuvres = 0;                   // operator detours off the track, spread over the survey
  double manoeuvre_offset = 7.0;        // m towards open water at the detour's widest
  double manoeuvre_duration_s = 70.0;
  double pan_transition_s = 6.0;  // the camera's pan from one side to the other
  void Check() const;
};

// Sensor noise model (docs/simulator.md, "The boat and its sensors"), after paper §5.1: GPS
// "up to 2.5 m fluctuations" from the atmosphere, skewed farther under trees; compass "up to
// 10 degree deviations ... during peak motor currents"; gyro "within 1 deg/s after bias
// estimation". Gauss-Markov processes are first-order (exponentially correlated) with the
// given standard deviation and correlation time.
struct SensorNoiseOptions {
  double gps_sigma = 1.0;            // m per axis: fluctuations of about +-2.5 m peak
  double gps_correlation_s = 3.0;    // correlated over seconds, not minutes
  double gps_bias_per_minute = 0.5;  // biased stretches (under trees) per minute on average
  double gps_bias_min = 1.0, gps_bias_max = 1.5;        // m, offset of a stretch
  double gps_bias_min_s = 10.0, gps_bias_max_s = 30.0;  // s, its length
  // Compass: a typical error of a few degrees (this Gauss-Markov process, peaks ~2.5 sigma)...
  double compass_sigma_deg = 1.5;
  double compass_correlation_s = 5.0;
  // ...plus the motor-current deviation: the thrusters' differential current, which follows
  // the path controller's turn command (the course's rate of turn, low-passed over
  // compass_turn_lag_s for the motors' response), deflects the compass by this gain (s)
  // times that rate. Shore curves give a degree or two; the sharp corners of the route and
  // the operator's detours are the peaks, clipped (with the rest) at compass_max_deg.
  double compass_turn_gain_s = 1.5;
  double compass_turn_lag_s = 3.0;
  double compass_max_deg = 10.0;
  double imu_bias_deg_s = 0.5;   // constant yaw-rate bias (random sign per survey)
  double imu_noise_deg_s = 1.0;  // white noise per reading
  void Check() const;
};

// The boat along the legs (straight transits between them) at 10 Hz: kStep seconds apart.
inline constexpr double kStateStep = 0.1;
std::vector<BoatState> SimulateBoat(const std::vector<RouteLeg>& legs,
                                    const TrajectoryOptions& options, uint64_t seed);
// Noisy sensor readings, one per state.
std::vector<Measurement> SimulateSensors(const std::vector<BoatState>& states,
                                         const SensorNoiseOptions& options, uint64_t seed);

}  // namespace rivage::sim
