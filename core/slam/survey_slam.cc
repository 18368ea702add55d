#include "core/slam/survey_slam.h"

#include <cmath>
#include <future>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "core/slam/feature_tracker.h"
#include "core/slam/shore_map.h"
#include "core/slam/triangulation.h"
#include "core/util/error.h"
#include "core/util/image_io.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage::slam {
namespace {

std::vector<Rigid3d> CamerasOf(const SlamGraph& graph, const std::vector<BoatState>& states) {
  std::vector<Rigid3d> cameras(graph.frames.size());
  for (size_t i = 0; i < cameras.size(); ++i) {
    cameras[i] = WorldFromCamera(states[i], graph.frames[i].pan, graph.frames[i].tilt);
  }
  return cameras;
}

// Inlier observations of landmark j: the cameras and pixels.
void InlierViews(const SlamGraph& graph, const std::vector<Rigid3d>& cameras, size_t j,
                 std::vector<Rigid3d>* views, std::vector<Eigen::Vector2d>* pixels) {
  views->clear();
  pixels->clear();
  const FeatureTrack& track = graph.tracks[j];
  for (size_t k = 0; k < track.observations.size(); ++k) {
    if (!graph.landmarks[j].inlier[k]) continue;
    views->push_back(cameras[track.observations[k].frame]);
    pixels->push_back(track.observations[k].pixel);
  }
}

// Marks outlier observations and degenerate landmarks with the current estimate.
void CheckLandmarks(const SlamOptions& options, SlamGraph* graph) {
  const std::vector<Rigid3d> cameras = CamerasOf(*graph, graph->states);
  std::vector<Rigid3d> views;
  std::vector<Eigen::Vector2d> pixels;
  for (size_t j = 0; j < graph->tracks.size(); ++j) {
    Landmark& l = graph->landmarks[j];
    if (l.status != LandmarkStatus::kValid) continue;
    const FeatureTrack& track = graph->tracks[j];
    for (size_t k = 0; k < track.observations.size(); ++k) {
      if (!l.inlier[k]) continue;
      const TrackObservation& obs = track.observations[k];
      l.inlier[k] = ReprojectionErrorPx(graph->camera, cameras[obs.frame], l.point, obs.pixel) <=
                    options.max_observation_error_px;
    }
    InlierViews(*graph, cameras, j, &views, &pixels);
    l.status = CheckLandmark(graph->camera, views, pixels, options, options.max_landmark_error_px,
                             l.point);
  }
}

}  // namespace

SlamResult OptimiseSlam(const CameraModel& camera, std::vector<SlamFrame> frames,
                        std::vector<FeatureTrack> tracks, const SlamOptions& options,
                        Feedback* feedback) {
  options.Check();
  const Timer timer;
  Feedback progress(feedback, 0.0, 1.0);
  SlamResult result;
  SlamGraph& graph = result.graph;
  graph.camera = camera;
  graph.frames = std::move(frames);
  graph.tracks = std::move(tracks);
  const int n = static_cast<int>(graph.frames.size());
  for (const FeatureTrack& track : graph.tracks) {
    for (const TrackObservation& obs : track.observations) {
      RIVAGE_CHECK(obs.frame >= 0 && obs.frame < n,
                   StringPrintf("slam: track %lld observes frame %d of %d",
                                static_cast<long long>(track.id), obs.frame, n));
    }
  }
  InitialiseStatesFromSensors(&graph);
  result.initial_states = graph.states;

  // Landmarks from their own track and the sensor poses.
  const std::vector<Rigid3d> initial_cameras = CamerasOf(graph, graph.states);
  graph.landmarks.resize(graph.tracks.size());
  std::vector<Rigid3d> views;
  std::vector<Eigen::Vector2d> pixels;
  for (size_t j = 0; j < graph.tracks.size(); ++j) {
    Landmark& l = graph.landmarks[j];
    l.id = graph.tracks[j].id;
    l.inlier.assign(graph.tracks[j].observations.size(), true);
    InlierViews(graph, initial_cameras, j, &views, &pixels);
    l.status =
        TriangulateLandmark(camera, views, pixels, options, options.max_initial_error_px, &l.point);
  }
  progress.ThrowIfCancelled();

  // Overlapping windows, then the whole survey, then once more without the outliers.
  const int stride = options.window_frames - options.window_overlap;
  const int window_count =
      n > options.window_frames ? 1 + (n - options.window_frames + stride - 1) / stride : 0;
  const int total_steps = window_count + 2;
  int step = 0;
  for (int w = 0; w < window_count; ++w) {
    const int first = w * stride;
    const int last = std::min(n, first + options.window_frames);
    progress.SetProgress(static_cast<double>(step++) / total_steps,
                         StringPrintf("optimising window %d/%d", w + 1, window_count));
    const Timer solve_timer;
    const SolveStats stats =
        SolveSlamGraph(options, first, last, options.window_iterations, &graph);
    result.solves.push_back({first, last, stats.iterations, stats.landmarks, stats.observations,
                             solve_timer.ElapsedSeconds()});
    result.solver_iterations += stats.iterations;
    progress.ThrowIfCancelled();
  }
  result.windows = window_count;
  for (int round = 0; round < 2; ++round) {
    progress.SetProgress(
        static_cast<double>(step++) / total_steps,
        round == 0 ? "optimising the whole survey" : "dropping outliers and re-optimising");
    if (round > 0) CheckLandmarks(options, &graph);
    const Timer solve_timer;
    const SolveStats stats = SolveSlamGraph(options, 0, n, options.global_iterations, &graph);
    result.solves.push_back({0, n, stats.iterations, stats.landmarks, stats.observations,
                             solve_timer.ElapsedSeconds()});
    result.solver_iterations += stats.iterations;
    progress.ThrowIfCancelled();
  }
  CheckLandmarks(options, &graph);

  // Metrics over the same observations before and after.
  result.frame_observations.assign(n, 0);
  std::vector<double> sum_before(n, 0.0), sum_after(n, 0.0);
  const std::vector<Rigid3d> final_cameras = CamerasOf(graph, graph.states);
  double total_before = 0.0, total_after = 0.0;
  // "Before" re-triangulates each kept landmark from its inlier observations alone.
  SlamOptions lenient = options;
  lenient.min_track_length = 2;
  lenient.min_parallax_deg = 0.0;
  for (size_t j = 0; j < graph.tracks.size(); ++j) {
    Landmark& l = graph.landmarks[j];
    if (l.status != LandmarkStatus::kValid) {
      ++result.landmarks_dropped[LandmarkStatusName(l.status)];
      continue;
    }
    ++result.landmarks_valid;
    InlierViews(graph, initial_cameras, j, &views, &pixels);
    Eigen::Vector3d before = l.point;
    TriangulateLandmark(camera, views, pixels, lenient, std::numeric_limits<double>::infinity(),
                        &before);
    const FeatureTrack& track = graph.tracks[j];
    for (size_t k = 0; k < track.observations.size(); ++k) {
      if (!l.inlier[k]) {
        ++result.outlier_observations;
        continue;
      }
      const TrackObservation& obs = track.observations[k];
      double e_before = ReprojectionErrorPx(camera, initial_cameras[obs.frame], before, obs.pixel);
      // A point behind a sensor camera has no reprojection: count it at the initial
      // rejection threshold rather than leave it out.
      if (!std::isfinite(e_before)) e_before = options.max_initial_error_px;
      const double e_after =
          ReprojectionErrorPx(camera, final_cameras[obs.frame], l.point, obs.pixel);
      sum_before[obs.frame] += e_before;
      sum_after[obs.frame] += e_after;
      ++result.frame_observations[obs.frame];
      total_before += e_before;
      total_after += e_after;
      ++result.observations;
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  result.frame_error_before.assign(n, nan);
  result.frame_error_after.assign(n, nan);
  for (int i = 0; i < n; ++i) {
    if (result.frame_observations[i] == 0) continue;
    result.frame_error_before[i] = sum_before[i] / result.frame_observations[i];
    result.frame_error_after[i] = sum_after[i] / result.frame_observations[i];
  }
  result.reproj_before_px = result.observations ? total_before / result.observations : nan;
  result.reproj_after_px = result.observations ? total_after / result.observations : nan;

  ClassifyLandmarks(options, &graph);
  for (const Landmark& l : graph.landmarks) {
    if (l.status == LandmarkStatus::kValid) ++result.landmark_classes[LandmarkClassName(l.cls)];
  }
  result.optimisation_s = timer.ElapsedSeconds();
  progress.SetProgress(1.0, "optimised");
  return result;
}

namespace {
struct LoadedImage {
  cv::Mat image;
  std::string error;
};
}  // namespace

std::vector<FeatureTrack> TrackSurveyFeatures(const Survey& survey,
                                              const std::vector<SlamFrame>& frames,
                                              const TrackerOptions& options, Feedback* feedback,
                                              TrackingStats* stats) {
  const Timer timer;
  Feedback progress(feedback, 0.0, 1.0);  // a null feedback is allowed
  FeatureTracker tracker(options);
  TrackingStats local;
  bool break_next = true;
  cv::Size image_size;
  // Decode the next image on a second thread while this one is tracked.
  auto load = [&](size_t i) {
    return std::async(std::launch::async, [&survey, &frames, i]() {
      // An unreadable image comes back empty, with why, and is counted by the tracker loop.
      LoadedImage loaded;
      try {
        loaded.image =
            ReadImage(survey.ImagePath(survey.frames[frames[i].frame_index]), ImageMode::kGray);
      } catch (const Error& e) {
        loaded.error = e.what();
      }
      return loaded;
    });
  };
  std::future<LoadedImage> next;
  if (!frames.empty()) next = load(0);
  for (size_t i = 0; i < frames.size(); ++i) {
    progress.ThrowIfCancelled();
    if (i % 5 == 0) {
      progress.SetProgress(static_cast<double>(i) / frames.size(),
                           StringPrintf("tracking %zu/%zu", i + 1, frames.size()));
    }
    const Frame& frame = survey.frames[frames[i].frame_index];
    LoadedImage loaded = next.get();
    const cv::Mat gray = loaded.image;
    if (i + 1 < frames.size()) next = load(i + 1);
    if (gray.empty()) {
      ++local.images_unreadable;
      local.unreadable_messages.push_back(
          loaded.error.empty() ? survey.ImagePath(frame) + ": empty image" : loaded.error);
      break_next = true;
      continue;
    }
    // Resized images are used at scale (below); another aspect ratio is another camera.
    const double aspect = static_cast<double>(gray.cols) / gray.rows,
                 camera_aspect = static_cast<double>(survey.camera.width) / survey.camera.height;
    if (std::abs(aspect / camera_aspect - 1) > 0.01) {
      ++local.images_unreadable;
      local.unreadable_messages.push_back(
          StringPrintf("%s: image is %dx%d but the camera is %dx%d, another aspect ratio",
                       survey.ImagePath(frame).c_str(), gray.cols, gray.rows, survey.camera.width,
                       survey.camera.height));
      break_next = true;
      continue;
    }
    if (image_size.empty()) image_size = gray.size();
    RIVAGE_CHECK(
        gray.size() == image_size,
        StringPrintf("slam: %s is %dx%d, earlier images %dx%d", survey.ImagePath(frame).c_str(),
                     gray.cols, gray.rows, image_size.width, image_size.height));
    const bool new_segment = break_next || i == 0 || frames[i].segment != frames[i - 1].segment;
    tracker.AddImage(static_cast<int>(i), gray, new_segment);
    break_next = false;
    ++local.images_tracked;
  }
  local.tracking_s = timer.ElapsedSeconds();
  if (stats) *stats = local;
  progress.SetProgress(1.0, "tracked");
  std::vector<FeatureTrack> tracks = tracker.Finish();
  // Observations are in the calibrated camera's pixels even if the images were resized.
  if (!image_size.empty() &&
      (image_size.width != survey.camera.width || image_size.height != survey.camera.height)) {
    const double sx = static_cast<double>(survey.camera.width) / image_size.width;
    const double sy = static_cast<double>(survey.camera.height) / image_size.height;
    for (FeatureTrack& track : tracks) {
      for (TrackObservation& obs : track.observations) {
        obs.pixel = {(obs.pixel.x() + 0.5) * sx - 0.5, (obs.pixel.y() + 0.5) * sy - 0.5};
      }
    }
  }
  return tracks;
}

}  // namespace rivage::slam
