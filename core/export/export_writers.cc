#include "core/export/export_writers.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/labels/label_io.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace rivage::exports {
namespace {

nlohmann::json PolygonJson(const changes::Annotation& a) {
  nlohmann::json points = nlohmann::json::array();
  for (const Eigen::Vector2d& p : a.polygon) points.push_back({p.x(), p.y()});
  return points;
}

// A JSON number, or null when not finite.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string DataUri(const std::string& path, const char* mime) {
  if (path.empty() || !FileExists(path)) return {};
  return std::string("data:") + mime + ";base64," + Base64(ReadTextFile(path));
}

std::string Percent(int n, int total) {
  return total > 0 ? StringPrintf("%d (%.0f %%)", n, 100.0 * n / total) : std::to_string(n);
}

}  // namespace

std::string PairsCsv(const std::vector<ExportPair>& pairs) {
  std::string out =
      "comparison,pair,a_survey,a_seq,b_survey,b_seq,auto_quality,labelled_quality,energy,"
      "consistency\n";
  for (const ExportPair& p : pairs) {
    out += std::to_string(p.comparison) + ',' + std::to_string(p.index) + ',' +
           labels::CsvField(p.a_survey) + ',' + std::to_string(p.a_seq) + ',' +
           labels::CsvField(p.b_survey) + ',' + std::to_string(p.b_seq) + ',' + p.auto_quality +
           ',' + p.labelled_quality + ',' + labels::CsvNumber(p.energy) + ',' +
           labels::CsvNumber(p.consistency) + '\n';
  }
  return out;
}

std::string ChangesGeoJson(const std::vector<PlacedAnnotation>& annotations) {
  nlohmann::json features = nlohmann::json::array();
  for (const PlacedAnnotation& placed : annotations) {
    const changes::Annotation& a = placed.annotation;
    nlohmann::json geometry;  // null without a place (kept, never dropped)
    if (placed.lon_lat.allFinite()) {
      geometry = {{"type", "Point"}, {"coordinates", {placed.lon_lat.x(), placed.lon_lat.y()}}};
    }
    const cv::Rect2d box = a.BoundingBox();
    features.push_back({{"type", "Feature"},
                        {"id", a.id},
                        {"geometry", geometry},
                        {"properties",
                         {{"id", a.id},
                          {"comparison", a.comparison},
                          {"pair", a.pair},
                          {"image", std::string(1, a.image)},
                          {"survey", a.survey},
                          {"frame_seq", a.frame_seq},
                          {"category", a.category},
                          {"note", a.note},
                          {"severity", a.severity},
                          {"x", Number(a.place.x())},
                          {"y", Number(a.place.y())},
                          {"z", Number(a.place.z())},
                          {"bbox", {box.x, box.y, box.width, box.height}},
                          {"image_size", {a.image_width, a.image_height}},
                          {"polygon", PolygonJson(a)},
                          {"candidate", a.candidate},
                          {"author", a.author},
                          {"created_at", a.created_at}}}});
  }
  const nlohmann::json doc = {
      {"type", "FeatureCollection"}, {"name", "rivage_changes"}, {"features", features}};
  return doc.dump(1) + "\n";
}

std::string ChangesCoco(const std::vector<PlacedAnnotation>& annotations) {
  std::vector<std::string> names = changes::DefaultChangeCategories();
  for (const PlacedAnnotation& p : annotations) {
    if (std::find(names.begin(), names.end(), p.annotation.category) == names.end()) {
      names.push_back(p.annotation.category);
    }
  }
  nlohmann::json categories = nlohmann::json::array();
  for (size_t i = 0; i < names.size(); ++i) {
    categories.push_back({{"id", i + 1}, {"name", names[i]}, {"supercategory", "change"}});
  }
  std::map<std::string, int> image_ids;  // "survey/seq" -> id
  nlohmann::json images = nlohmann::json::array(), regions = nlohmann::json::array();
  for (const PlacedAnnotation& p : annotations) {
    const changes::Annotation& a = p.annotation;
    const std::string key = a.survey + "/" + std::to_string(a.frame_seq);
    auto [it, added] = image_ids.emplace(key, static_cast<int>(image_ids.size()) + 1);
    if (added) {
      images.push_back({{"id", it->second},
                        {"file_name", p.image_file},
                        {"width", a.image_width},
                        {"height", a.image_height},
                        {"survey", a.survey},
                        {"frame_seq", a.frame_seq}});
    }
    nlohmann::json flat = nlohmann::json::array();
    for (const Eigen::Vector2d& q : a.polygon) {
      flat.push_back(q.x());
      flat.push_back(q.y());
    }
    const cv::Rect2d box = a.BoundingBox();
    const int category =
        static_cast<int>(std::find(names.begin(), names.end(), a.category) - names.begin()) + 1;
    regions.push_back({{"id", a.id},
                       {"image_id", it->second},
                       {"category_id", category},
                       {"segmentation", {flat}},
                       {"bbox", {box.x, box.y, box.width, box.height}},
                       {"area", a.Area()},
                       {"iscrowd", 0},
                       {"attributes",
                        {{"note", a.note},
                         {"severity", a.severity},
                         {"comparison", a.comparison},
                         {"pair", a.pair}}}});
  }
  const nlohmann::json doc = {
      {"info", {{"description", "Rivage change annotations"}, {"version", "1"}}},
      {"images", images},
      {"annotations", regions},
      {"categories", categories}};
  return doc.dump(1) + "\n";
}

std::string ReportHtml(const ReportInput& in) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
       HtmlEscape(in.title) +
       "</title>\n<style>body{font-family:sans-serif;margin:2em}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;"
       "text-align:right}img{image-rendering:pixelated;margin:2px}.change{margin:1em 0}"
       "</style></head><body>\n<h1>" +
       HtmlEscape(in.title) + "</h1>\n";
  for (const ReportComparison& c : in.comparisons) {
    const int n = static_cast<int>(c.pairs.size());
    h += StringPrintf("<h2>Comparison %lld: %s &rarr; %s</h2>\n", static_cast<long long>(c.id),
                      HtmlEscape(c.a_survey).c_str(), HtmlEscape(c.b_survey).c_str());
    h += "<table><tr><th></th><th>precise</th><th>coarse</th><th>misaligned</th><th>pairs</th></"
         "tr>\n";
    h += "<tr><th>automatic</th><td>" + Percent(c.auto_precise, n) + "</td><td>" +
         Percent(c.auto_coarse, n) + "</td><td>" + Percent(c.auto_misaligned, n) + "</td><td>" +
         std::to_string(n) + "</td></tr>\n";
    h += "<tr><th>labelled</th><td>" + Percent(c.labelled.precise, c.labelled.total()) +
         "</td><td>" + Percent(c.labelled.coarse, c.labelled.total()) + "</td><td>" +
         Percent(c.labelled.misaligned, c.labelled.total()) + "</td><td>" +
         std::to_string(c.labelled.total()) + "</td></tr></table>\n";
    h += "<details><summary>Pairs</summary><table><tr><th>pair</th><th>a_seq</th><th>b_seq</th>"
         "<th>auto</th><th>labelled</th><th>energy</th><th>consistency</th></tr>\n";
    for (const ExportPair& p : c.pairs) {
      h += StringPrintf(
          "<tr><td>%d</td><td>%lld</td><td>%lld</td><td>%s</td><td>%s</td>"
          "<td>%.4g</td><td>%.2f</td></tr>\n",
          p.index, static_cast<long long>(p.a_seq), static_cast<long long>(p.b_seq),
          HtmlEscape(p.auto_quality).c_str(), HtmlEscape(p.labelled_quality).c_str(), p.energy,
          p.consistency);
    }
    h += "</table></details>\n";
  }
  h += StringPrintf("<h2>Changes (%zu)</h2>\n", in.changes.size());
  const std::string map = DataUri(in.map_png, "image/png");
  if (!map.empty()) h += "<p><img alt=\"map of the changes\" src=\"" + map + "\"></p>\n";
  for (size_t i = 0; i < in.changes.size(); ++i) {
    const ReportChange& rc = in.changes[i];
    const changes::Annotation& a = rc.placed.annotation;
    h += StringPrintf(
        "<div class=\"change\"><h3>%zu. %s (severity %d)</h3><p>comparison %lld, "
        "pair %d, image %c (survey %s, frame %lld)",
        i + 1, HtmlEscape(a.category).c_str(), a.severity, static_cast<long long>(a.comparison),
        a.pair, a.image, HtmlEscape(a.survey).c_str(), static_cast<long long>(a.frame_seq));
    if (rc.placed.lon_lat.allFinite()) {
      h += StringPrintf(", %.6f&deg; N %.6f&deg; E", rc.placed.lon_lat.y(), rc.placed.lon_lat.x());
    }
    h += "</p>";
    if (!a.note.empty()) h += "<p>" + HtmlEscape(a.note) + "</p>";
    for (const auto& [file, mime, alt] :
         {std::tuple<std::string, const char*, const char*>{rc.crop_a, "image/png", "reference"},
          {rc.crop_b, "image/png", "target"},
          {rc.flicker_gif, "image/gif", "flicker"}}) {
      const std::string uri = DataUri(file, mime);
      if (!uri.empty()) h += std::string("<img alt=\"") + alt + "\" src=\"" + uri + "\">";
    }
    h += "</div>\n";
  }
  h += "</body></html>\n";
  return h;
}

cv::Mat CropAround(const cv::Mat& image, const cv::Rect2d& box, int margin) {
  cv::Rect r(static_cast<int>(std::floor(box.x)) - margin,
             static_cast<int>(std::floor(box.y)) - margin,
             static_cast<int>(std::ceil(box.width)) + 2 * margin,
             static_cast<int>(std::ceil(box.height)) + 2 * margin);
  r &= cv::Rect(0, 0, image.cols, image.rows);
  if (r.empty()) return cv::Mat();
  return image(r).clone();
}

cv::Mat DrawChangeMap(const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
                      const std::vector<Eigen::Vector2d>& places, int width, int height) {
  cv::Mat map(height, width, CV_8UC3, cv::Scalar(250, 245, 240));
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e18), hi = -lo;
  auto extend = [&](const Eigen::Vector2d& p) {
    if (!p.allFinite()) return;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& t : trajectories) std::for_each(t.begin(), t.end(), extend);
  std::for_each(places.begin(), places.end(), extend);
  if (!(lo.x() <= hi.x())) return map;
  const double margin = 30;
  const double scale = std::min((width - 2 * margin) / std::max(hi.x() - lo.x(), 1.0),
                                (height - 2 * margin) / std::max(hi.y() - lo.y(), 1.0));
  auto pixel = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>(std::lround(margin + (p.x() - lo.x()) * scale)),
                     static_cast<int>(std::lround(height - margin - (p.y() - lo.y()) * scale)));
  };
  const cv::Scalar colours[] = {{180, 110, 30}, {40, 150, 40}, {160, 60, 160}, {30, 140, 200}};
  for (size_t i = 0; i < trajectories.size(); ++i) {
    std::vector<cv::Point> line;
    for (const Eigen::Vector2d& p : trajectories[i]) {
      if (p.allFinite()) line.push_back(pixel(p));
    }
    cv::polylines(map, line, false, colours[i % 4], 2, cv::LINE_AA);
  }
  for (size_t i = 0; i < places.size(); ++i) {
    if (!places[i].allFinite()) continue;
    cv::circle(map, pixel(places[i]), 7, cv::Scalar(30, 30, 220), cv::FILLED, cv::LINE_AA);
    cv::putText(map, std::to_string(i + 1), pixel(places[i]) + cv::Point(9, -6),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(30, 30, 160), 1, cv::LINE_AA);
  }
  // A scale bar of 10 m, and north.
  const int bar = static_cast<int>(10 * scale);
  cv::line(map, {10, height - 10}, {10 + bar, height - 10}, cv::Scalar(0, 0, 0), 2);
  cv::putText(map, "10 m", {12, height - 16}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0));
  cv::putText(map, "N ^", {width - 40, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
  return map;
}

std::string Base64(const std::string& bytes) {
  static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v =
        (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    out += kTable[v >> 18];
    out += kTable[(v >> 12) & 63];
    out += kTable[(v >> 6) & 63];
    out += kTable[v & 63];
  }
  if (i < bytes.size()) {
    uint32_t v = uint8_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= uint8_t(bytes[i + 1]) << 8;
    out += kTable[v >> 18];
    out += kTable[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kTable[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace rivage::exports
