#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/camera_model.h"
#include "core/geometry/rigid3.h"
#include "core/survey/frame.h"

namespace rivage {

// Where the local metric frame sits on Earth: a UTM zone and the easting/northing of the
// local origin. All surveys of one lake share an origin so their frames compare directly.
struct GeoOrigin {
  int utm_zone = 32;
  bool north = true;
  double easting = 0.0;
  double northing = 0.0;
};

struct Date {
  int year = 0;
  int month = 0;
  int day = 0;
  std::string ToIso() const;  // YYYY-MM-DD
  // Days since 1970-01-01 (proleptic Gregorian).
  long DaysSinceEpoch() const;
};

// Parses a Symphony survey id "YYMMDD" (20YY); nullopt when it is not a valid date.
std::optional<Date> DateFromSurveyId(const std::string& id);

// A dated sequence of frames seen by one camera. Images are referenced, never held: load
// them on demand with LoadFrameImage().
struct Survey {
  std::string id;    // e.g. "140106"
  std::string root;  // the survey's folder
  std::optional<Date> date;
  CameraModel camera;
  GeoOrigin origin;
  std::vector<Frame> frames;

  std::string ImagePath(const Frame& frame) const;
  Rigid3d WorldFromCamera(const Frame& frame) const;
  Eigen::Vector3d ViewDirection(const Frame& frame) const;
  size_t CountImages() const;
};

}  // namespace rivage
