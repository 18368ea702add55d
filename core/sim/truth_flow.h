#pragma once

#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

#include "core/geometry/camera_model.h"
#include "core/geometry/rigid3.h"
#include "core/sim/season.h"
#include "core/sim/truth_io.h"
#include "core/sim/world.h"

namespace rivage::sim {

// True dense correspondence between two simulated frames, for scoring registration.
//
// For each pixel of A: the surface point it sees (sky and water have none), projected into
// B. The result is a CV_32FC2 flow: (x_B - x_A, y_B - y_A) in pixels, the displacement a
// dense registration should find; NaN where A sees no surface, where the point falls outside
// B's image, or where B does not see that point (hidden behind something, under water, or
// gone: leaves that fell, a change). Visibility compares B's depth along the ray to the
// point's distance (tolerance 1 % + 5 cm).
cv::Mat TrueCorrespondence(const World& world, const CameraModel& camera,
                           const Appearance& appearance_a, const Rigid3d& world_from_camera_a,
                           const Appearance& appearance_b, const Rigid3d& world_from_camera_b,
                           int threads = 2);

// A simulated survey folder, ready to rebuild its frames' geometry.
struct SimulatedSurvey {
  std::string dir;
  SurveyTruth truth;
  CameraModel camera;  // as the importer reads it
  Appearance appearance;
  WorldOptions world_options;
};
// Reads truth/ and the CSV's camera. Throws rivage::Error when the folder has no truth.
SimulatedSurvey LoadSimulatedSurvey(const std::string& survey_dir);

// TrueCorrespondence from frame seq_a of survey A to frame seq_b of survey B (two simulated
// folders of the same world: same seed). Throws rivage::Error naming what does not match.
cv::Mat TrueFlowBetweenSurveys(const std::string& survey_a, seq_t seq_a,
                               const std::string& survey_b, seq_t seq_b, int threads = 2);

}  // namespace rivage::sim
