#include "core/slam/survey_slam.h"

#include <gtest/gtest.h>

#include "core/slam/truth_metrics.h"
#include "tests/core/slam/synthetic_survey.h"

namespace rivage {
namespace {

TEST(OptimiseSlam, SyntheticSurveyBeatsTheSensors) {
  const test::SyntheticSurvey survey = test::MakeSyntheticSurvey({});
  SlamOptions options;
  const SlamResult result = OptimiseSlam(survey.camera, survey.frames, survey.tracks, options, nullptr);
  const TruthMetrics truth = EvaluateAgainstTruth(result, survey.truth);
  std::printf("before %.2f px after %.2f px, position %.3f m (gps %.3f m), heading %.3f deg (compass %.3f), "
              "landmarks %d, obs %d, outliers %d, bias %.4f, %.2f s\n",
              result.reproj_before_px, result.reproj_after_px, truth.position_rmse_m, truth.gps_rmse_m,
              truth.heading_rmse_deg, truth.compass_rmse_deg, result.landmarks_valid, result.observations,
              result.outlier_observations, result.graph.imu_bias, result.optimisation_s);
  for (const auto& [k, v] : result.landmarks_dropped) std::printf("  dropped %s: %d\n", k.c_str(), v);
  EXPECT_EQ(truth.frames, 150);
  EXPECT_GT(result.reproj_before_px, 4.0);
  EXPECT_LT(result.reproj_after_px, 1.0);
  EXPECT_LT(truth.position_rmse_m, 0.5);
  EXPECT_LT(truth.position_rmse_m, 0.6 * truth.gps_rmse_m);
  EXPECT_LT(truth.heading_rmse_deg, 1.0);
  EXPECT_GT(result.landmarks_valid, 500);
}

}  // namespace
}  // namespace rivage
