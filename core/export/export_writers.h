#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "core/changes/annotation.h"
#include "core/labels/label.h"
#include "core/survey/frame.h"

namespace rivage::exports {

// The export of a project (`rivage-cli export P.rivage --out DIR`, docs/labels.md): text
// builders here, free of the project file, so that the GUI and tests call the same code.

// One row of pairs.csv.
struct ExportPair {
  int64_t comparison = 0;
  int index = 0;
  std::string a_survey, b_survey;
  seq_t a_seq = 0, b_seq = 0;
  std::string auto_quality;      // precise | coarse | misaligned
  std::string labelled_quality;  // the latest quality label; empty when none
  double energy = 0.0;
  double consistency = 0.0;  // share of pixels passing the forward-backward check
};
std::string PairsCsv(const std::vector<ExportPair>& pairs);

// An annotation with where it lies on Earth (lon, lat in degrees; NaN when it has no place).
struct PlacedAnnotation {
  changes::Annotation annotation;
  Eigen::Vector2d lon_lat = Eigen::Vector2d::Constant(NAN);
  std::string image_file;  // the annotated frame's image (absolute path)
};

// A GeoJSON FeatureCollection: one Feature per annotation, a Point at its place (WGS84
// lon/lat; geometry null when it has none), its fields as properties.
std::string ChangesGeoJson(const std::vector<PlacedAnnotation>& annotations);

// COCO: one image per annotated frame (file_name, width, height), one annotation per region
// (segmentation polygon, bbox [x, y, w, h], area, category_id), the categories used plus the
// default ones.
std::string ChangesCoco(const std::vector<PlacedAnnotation>& annotations);

// report.html's contents; images are files whose bytes are embedded as data URIs.
struct ReportChange {
  PlacedAnnotation placed;
  std::string crop_a, crop_b, flicker_gif;  // PNG, PNG, GIF files
};
struct ReportComparison {
  int64_t id = 0;
  std::string a_survey, b_survey;
  std::vector<ExportPair> pairs;
  labels::QualityCounts labelled;  // latest labels
  int auto_precise = 0, auto_coarse = 0, auto_misaligned = 0;
};
struct ReportInput {
  std::string title;
  std::vector<ReportComparison> comparisons;
  std::vector<ReportChange> changes;
  std::string map_png;  // the map image (trajectories and change places)
};
// One self-contained page (no external file or network resource).
std::string ReportHtml(const ReportInput& input);

// The crop of `image` around `box` (grown by `margin` px, clipped to the image).
cv::Mat CropAround(const cv::Mat& image, const cv::Rect2d& box, int margin = 24);

// A map image: each trajectory (local metres) as a polyline in its colour, the change places
// as numbered red discs, north up, equal scale on both axes.
cv::Mat DrawChangeMap(const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
                      const std::vector<Eigen::Vector2d>& places, int width = 640,
                      int height = 480);

std::string Base64(const std::string& bytes);
// HTML text escaping (&, <, >, ", ').
std::string HtmlEscape(const std::string& text);

}  // namespace rivage::exports
