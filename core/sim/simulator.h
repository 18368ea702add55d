#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/camera_model.h"
#include "core/sim/renderer.h"
#include "core/sim/trajectory.h"
#include "core/sim/world.h"
#include "core/survey/survey.h"
#include "core/util/feedback.h"

namespace rivage::sim {

// Writes simulated surveys of the lake in the Symphony Lake layout, with ground truth under
// <survey>/truth/ (docs/simulator.md, docs/data-formats.md).
// The fewest frames per second: one image every 1000 s (an image step of 10,000).
inline constexpr double kMinFps = 1e-3;

struct SimulateOptions {
  // "tiny": two summer surveys three weeks apart of a ~100 m stretch of the north shore,
  // at 1 frame/s, half size (tests and checks). "demo": six surveys over 2014 around the
  // whole lake and the island, half size, one frame every 3 s (the pipeline's step).
  std::string preset = "tiny";
  std::vector<Date> dates;  // empty: the preset's dates
  uint64_t seed = 1;        // the world, the routes and the noise
  // Frames per second; 10 / fps must be a whole number of the recorder's 10 Hz images
  // (10, 5, 2, 1, 0.5, 1/3, ...), at least kMinFps. 0: the preset's.
  double fps = 0.0;
  // Image size: 1 = 704 x 480, 0.5 = 352 x 240. 0: the preset's.
  double scale = 0.0;
  int jpeg_quality = 90;  // fixed so that the bytes are reproducible
  // Distance along the shore of the tiny preset's stretch, metres.
  double tiny_length = 100.0;
  // More planted changes along the shore (WorldOptions::extra_changes; 10 cover the tiny
  // stretch, one every 9 m): a sample for measuring change candidates. 0: the six recorded.
  int extra_changes = 0;
  RenderOptions render;
  TrajectoryOptions trajectory;
  SensorNoiseOptions noise;
  CameraModel camera = CameraModel::SymphonyAxis();  // full-size camera (scaled by `scale`)
  // Write truth/points.csv: the true 3D points of a pixel grid of every frame, this many
  // pixels apart at full size.
  int truth_point_step = 48;
  // Rewrite only each survey's image_auxilliary.csv (the sensor readings) in folders that
  // were simulated with the same seed, preset, dates and fps: the images and the truth are
  // rendered from the true states alone, so a new noise model needs no re-rendering. The
  // folders' truth/poses.csv must match the planned states (else rivage::Error).
  bool sensors_only = false;
  // Replace survey folders that hold data simulate did not write (a real survey): without it,
  // such a folder is refused (rivage::Error) before anything is rendered.
  bool force = false;

  // Fills the zeros and the empty dates from the preset. Throws rivage::Error when unknown.
  void ApplyPreset();
  void Check() const;
};

struct SimulateResult {
  std::vector<std::string> survey_dirs;
  int frames = 0;
  double seconds = 0.0;
};

// Writes one folder per date, named YYMMDD, under out_dir. Deterministic: the same options
// give the same bytes. Whole or nothing: the surveys appear, each with its completion marker
// (core/util/atomic_output.h), only when all are rendered; on an error or cancellation
// (rivage::Cancelled) nothing of this run is left.
SimulateResult Simulate(const std::string& out_dir, SimulateOptions options, Feedback* feedback);

// The start hour (local solar time) and the overcast of a survey, drawn from seed and day.
void SurveyWeather(uint64_t seed, long day, double* start_hour, double* overcast);
// Days (since 1970-01-01) of the world's `count` changes for these survey dates: between
// consecutive dates, in turn.
std::vector<long> ChangeDays(const std::vector<Date>& dates, int count = World::kNumChanges);

}  // namespace rivage::sim
