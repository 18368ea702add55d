#include "core/changes/annotation.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::changes {

cv::Rect2d Annotation::BoundingBox() const {
  if (polygon.empty()) return {};
  double x0 = polygon[0].x(), y0 = polygon[0].y(), x1 = x0, y1 = y0;
  for (const Eigen::Vector2d& p : polygon) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

double Annotation::Area() const {
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& p = polygon[i];
    const Eigen::Vector2d& q = polygon[(i + 1) % polygon.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return std::abs(twice) / 2;
}

const std::vector<std::string>& DefaultChangeCategories() {
  static const std::vector<std::string> categories = {
      "vegetation_growth", "vegetation_loss", "fallen_tree", "object_added",
      "object_removed",    "water_level",     "erosion",     "other"};
  return categories;
}

bool IsValidCategoryName(std::string_view name) {
  if (name.empty() || name.size() > 40 || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::vector<Eigen::Vector2d> ParsePolygon(std::string_view text) {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::string_view> words, xy;
  std::string normalized(Trim(text));
  // Points are separated by spaces (runs of them count once).
  size_t pos = 0;
  while (pos < normalized.size()) {
    while (pos < normalized.size() && normalized[pos] == ' ') ++pos;
    size_t end = normalized.find(' ', pos);
    if (end == std::string::npos) end = normalized.size();
    if (end > pos) words.push_back(std::string_view(normalized).substr(pos, end - pos));
    pos = end;
  }
  for (size_t i = 0; i < words.size(); ++i) {
    SplitFields(words[i], ',', &xy);
    const auto x = xy.size() == 2 ? ParseDouble(xy[0]) : std::nullopt;
    const auto y = xy.size() == 2 ? ParseDouble(xy[1]) : std::nullopt;
    if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) {
      throw Error(
          StringPrintf("polygon: point %zu '%s' is not x,y", i + 1, std::string(words[i]).c_str()));
    }
    points.emplace_back(*x, *y);
  }
  return points;
}

std::string PolygonToText(const std::vector<Eigen::Vector2d>& polygon) {
  std::string out;
  char buffer[64];
  for (const Eigen::Vector2d& p : polygon) {
    if (!out.empty()) out += ' ';
    for (int i = 0; i < 2; ++i) {
      const auto r = std::to_chars(buffer, buffer + sizeof(buffer), p[i]);
      out.append(buffer, r.ptr);
      if (i == 0) out += ',';
    }
  }
  return out;
}

void ValidateAnnotation(const Annotation& a) {
  if (a.image != 'a' && a.image != 'b') throw Error("annotation: image must be a or b");
  if (a.polygon.size() < 3) {
    throw Error(StringPrintf("annotation: polygon has %zu points, at least 3 are needed",
                             a.polygon.size()));
  }
  if (a.image_width <= 0 || a.image_height <= 0) {
    throw Error("annotation: image size unknown");
  }
  for (size_t i = 0; i < a.polygon.size(); ++i) {
    const Eigen::Vector2d& p = a.polygon[i];
    if (p.x() < 0 || p.y() < 0 || p.x() > a.image_width || p.y() > a.image_height) {
      throw Error(StringPrintf("annotation: polygon point %zu (%g, %g) is outside the %dx%d image",
                               i + 1, p.x(), p.y(), a.image_width, a.image_height));
    }
  }
  if (a.Area() <= 0) throw Error("annotation: polygon has no area");
  if (!IsValidCategoryName(a.category)) {
    throw Error("annotation: category '" + a.category +
                "' is not a name of lower-case letters, digits and _ (e.g. fallen_tree)");
  }
  if (a.severity < 1 || a.severity > 3) {
    throw Error(StringPrintf("annotation: severity %d is not 1, 2 or 3", a.severity));
  }
}

}  // namespace rivage::changes
