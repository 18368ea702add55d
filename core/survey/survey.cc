#include "core/survey/survey.h"

#include <cstdio>

#include "core/geometry/symphony_pose.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace rivage {

const char* FrameFlagName(FrameFlag flag) {
  switch (flag) {
    case kFlagCameraMoving:
      return "camera_moving";
    case kFlagGpsRepeat:
      return "gps_repeat";
    case kFlagTimeNotMonotonic:
      return "time_not_monotonic";
    case kFlagTiltUnset:
      return "tilt_unset";
    case kFlagImageMissing:
      return "image_missing";
    case kFlagNone:
      break;
  }
  return "none";
}

std::string Date::ToIso() const { return StringPrintf("%04d-%02d-%02d", year, month, day); }

long Date::DaysSinceEpoch() const {
  // Howard Hinnant's days_from_civil.
  const int y = year - (month <= 2);
  const int era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097L + static_cast<long>(doe) - 719468L;
}

std::optional<Date> DateFromSurveyId(const std::string& id) {
  if (id.size() != 6) return std::nullopt;
  for (char c : id)
    if (c < '0' || c > '9') return std::nullopt;
  Date d{2000 + std::stoi(id.substr(0, 2)), std::stoi(id.substr(2, 2)), std::stoi(id.substr(4, 2))};
  static const int kDays[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (d.month < 1 || d.month > 12 || d.day < 1 || d.day > kDays[d.month - 1]) return std::nullopt;
  return d;
}

std::string Survey::ImagePath(const Frame& frame) const { return JoinPath(root, frame.image); }

Rigid3d Survey::WorldFromCamera(const Frame& f) const {
  return SymphonyWorldFromCamera(f.x, f.y, f.theta, f.pan, f.tilt);
}

Eigen::Vector3d Survey::ViewDirection(const Frame& f) const {
  return SymphonyViewDirection(f.theta, f.pan, f.tilt);
}

size_t Survey::CountImages() const {
  size_t n = 0;
  for (const Frame& f : frames) n += f.has_image();
  return n;
}

}  // namespace rivage
