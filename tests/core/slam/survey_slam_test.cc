#include "core/slam/survey_slam.h"

#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/slam/shore_map.h"
#include "core/slam/synthetic_survey.h"
#include "core/slam/truth_metrics.h"
#include "core/util/error.h"

namespace rivage {
namespace {

TEST(OptimiseSlam, SyntheticSurveyBeatsTheSensors) {
  const slam::synthetic::SyntheticSurvey survey = slam::synthetic::MakeSyntheticSurvey({});
  slam::SlamOptions options;
  const slam::SlamResult result =
      slam::OptimiseSlam(survey.camera, survey.frames, survey.tracks, options, nullptr);
  const slam::TruthMetrics truth = slam::EvaluateAgainstTruth(result, survey.truth);
  std::printf(
      "before %.2f px after %.2f px, position %.3f m (gps %.3f m), heading %.3f deg (compass "
      "%.3f), "
      "landmarks %d, obs %d, outliers %d, bias %.4f, %.2f s\n",
      result.reproj_before_px, result.reproj_after_px, truth.position_rmse_m, truth.gps_rmse_m,
      truth.heading_rmse_deg, truth.compass_rmse_deg, result.landmarks_valid, result.observations,
      result.outlier_observations, result.graph.imu_bias, result.optimisation_s);
  for (const auto& [k, v] : result.landmarks_dropped)
    std::printf("  dropped %s: %d\n", k.c_str(), v);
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

namespace rivage {
namespace {

TEST(OptimiseSlam, WindowedSolveMatchesTheSensorBeatingResult) {
  slam::synthetic::SyntheticSurveyOptions scene;
  scene.frames = 120;
  scene.points = 1000;
  scene.seed = 11;
  const slam::synthetic::SyntheticSurvey survey = slam::synthetic::MakeSyntheticSurvey(scene);
  slam::SlamOptions options;
  options.window_frames = 40;
  options.window_overlap = 10;
  const slam::SlamResult result =
      slam::OptimiseSlam(survey.camera, survey.frames, survey.tracks, options, nullptr);
  const slam::TruthMetrics truth = slam::EvaluateAgainstTruth(result, survey.truth);
  EXPECT_EQ(result.windows, 4);
  EXPECT_LT(result.reproj_after_px, 1.0);
  EXPECT_LT(truth.position_rmse_m, 0.6 * truth.gps_rmse_m);
  EXPECT_LT(truth.heading_rmse_deg, 1.0);
  // Per-frame errors for Fig. 7: defined wherever a frame has observations.
  for (size_t i = 0; i < result.frame_observations.size(); ++i) {
    if (result.frame_observations[i] > 0) {
      EXPECT_LT(result.frame_error_after[i], result.frame_error_before[i] + 1.0);
    }
  }
}

// Mistracked features (KLT jumping to another corner for one frame, or a track that slides
// onto another point half-way): the outlier rejection must drop exactly those observations
// (or the landmark), keep the clean ones, and the result must still beat the sensors.
TEST(OptimiseSlam, MistrackedObservationsAreRejected) {
  slam::synthetic::SyntheticSurveyOptions scene;
  scene.frames = 80;
  scene.points = 800;
  scene.seed = 5;
  slam::synthetic::SyntheticSurvey survey = slam::synthetic::MakeSyntheticSurvey(scene);
  std::set<std::pair<size_t, size_t>> bad;  // (track, observation)
  size_t corrupted_tracks = 0, clean_observations = 0;
  for (size_t j = 0; j < survey.tracks.size(); ++j) {
    std::vector<slam::TrackObservation>& obs = survey.tracks[j].observations;
    if (obs.size() >= 8 && j % 10 == 3) {  // one observation jumps 25-40 px
      const size_t k = obs.size() / 2;
      obs[k].pixel += Eigen::Vector2d(25.0 + static_cast<double>(j % 16), -12.0);
      bad.insert({j, k});
      ++corrupted_tracks;
    } else if (obs.size() >= 10 && j % 10 == 7) {  // the last 3 slide onto another point
      for (size_t k = obs.size() - 3; k < obs.size(); ++k) {
        obs[k].pixel += Eigen::Vector2d(0.0, 18.0 + 6.0 * static_cast<double>(k + 3 - obs.size()));
        bad.insert({j, k});
      }
      ++corrupted_tracks;
    } else {
      clean_observations += obs.size();
    }
  }
  ASSERT_GT(corrupted_tracks, 40u);
  const slam::SlamResult result =
      slam::OptimiseSlam(survey.camera, survey.frames, survey.tracks, slam::SlamOptions(), nullptr);
  int bad_kept = 0, bad_dropped = 0, clean_dropped = 0;
  for (size_t j = 0; j < survey.tracks.size(); ++j) {
    const slam::Landmark& l = result.graph.landmarks[j];
    for (size_t k = 0; k < survey.tracks[j].observations.size(); ++k) {
      const bool is_bad = bad.count({j, k}) > 0;
      const bool used = l.status == slam::LandmarkStatus::kValid && l.inlier[k];
      if (is_bad) {
        used ? ++bad_kept : ++bad_dropped;
      } else if (l.status == slam::LandmarkStatus::kValid && !l.inlier[k]) {
        ++clean_dropped;
      }
    }
  }
  EXPECT_EQ(bad_kept, 0) << "mistracked observations used by the map";
  EXPECT_GT(bad_dropped, 0);
  EXPECT_GT(result.outlier_observations, 0) << "the rejection itself was exercised";
  EXPECT_LT(clean_dropped, static_cast<int>(clean_observations / 100));
  const slam::TruthMetrics truth = slam::EvaluateAgainstTruth(result, survey.truth);
  EXPECT_LT(result.reproj_after_px, 1.0);
  EXPECT_LT(truth.position_rmse_m, 0.6 * truth.gps_rmse_m);
  EXPECT_LT(truth.heading_rmse_deg, 1.0);
}

TEST(OptimiseSlam, CancelsThroughFeedback) {
  slam::synthetic::SyntheticSurveyOptions scene;
  scene.frames = 30;
  scene.points = 200;
  const slam::synthetic::SyntheticSurvey survey = slam::synthetic::MakeSyntheticSurvey(scene);
  Feedback feedback;
  feedback.Cancel();
  EXPECT_THROW(slam::OptimiseSlam(survey.camera, survey.frames, survey.tracks, slam::SlamOptions(),
                                  &feedback),
               Cancelled);
}

TEST(ShoreMap, ClassifiesWaterSkyAndShore) {
  slam::SlamGraph graph;
  graph.frames.resize(1);
  graph.states.resize(1);
  const Eigen::Vector3d points[] = {{0, -10, 1.5}, {0, -10, -1.2}, {0, -400, 20}, {0, -20, 45}};
  for (int j = 0; j < 4; ++j) {
    slam::FeatureTrack track;
    track.id = j;
    track.observations = {{0, {0, 0}}};
    graph.tracks.push_back(track);
    slam::Landmark l;
    l.id = j;
    l.point = points[j];
    graph.landmarks.push_back(l);
  }
  EXPECT_EQ(slam::ClassifyLandmarks(slam::SlamOptions(), &graph), 1);
  EXPECT_EQ(graph.landmarks[0].cls, LandmarkClass::kShore);
  EXPECT_EQ(graph.landmarks[1].cls, LandmarkClass::kWater);
  EXPECT_EQ(graph.landmarks[2].cls, LandmarkClass::kSky);
  EXPECT_EQ(graph.landmarks[3].cls, LandmarkClass::kSky);
}

}  // namespace
}  // namespace rivage
