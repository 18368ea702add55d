#pragma once

#include <string>
#include <vector>

#include "core/slam/survey_slam.h"
#include "core/slam/truth_metrics.h"

namespace rivage::slam {

// The files SLAM writes for a survey (docs/data-formats.md, "SLAM outputs").
inline constexpr char kSlamPosesFile[] = "poses.csv";
inline constexpr char kSlamLandmarksFile[] = "landmarks.csv";
inline constexpr char kSlamTracksFile[] = "tracks.csv";
inline constexpr char kSlamReprojectionFile[] = "reprojection.csv";
inline constexpr char kSlamReportFile[] = "report.json";

// tracks.csv: one row per observation "track_id,seq,u,v", so the map and the shore mask can
// be rebuilt without tracking again.
std::string FormatTracksCsv(const std::vector<SlamFrame>& frames,
                            const std::vector<FeatureTrack>& tracks);
// Reads tracks.csv back against the used frames (matched by seq). Throws rivage::Error naming
// the file and line for malformed rows or a seq that is not a used frame.
std::vector<FeatureTrack> ParseTracksCsv(const std::string& text, const std::string& file_name,
                                         const std::vector<SlamFrame>& frames);

std::string FormatPosesCsv(const SlamResult& result);
std::string FormatLandmarksCsv(const SlamResult& result);
std::string FormatReprojectionCsv(const SlamResult& result);

// What else goes into report.json besides the result.
struct SlamReportContext {
  std::string survey_dir;
  int rows = 0;  // survey rows
  int step = 1;
  int segments = 0;
  std::map<std::string, int> skipped_rows;
  int images_tracked = 0;
  int images_unreadable = 0;
  bool tracks_reused = false;
  double tracking_s = 0.0;
  double time_s = 0.0;
  long peak_rss_kb = 0;
  const TruthMetrics* truth = nullptr;  // when the survey has simulator truth
};
std::string FormatSlamReport(const SlamResult& result, const SlamReportContext& context);

}  // namespace rivage::slam
