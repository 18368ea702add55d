#include "core/export/export_writers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/labels/label_io.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {
using testing::TempDir;

exports::PlacedAnnotation Placed(int64_t id, const std::string& category) {
  exports::PlacedAnnotation p;
  changes::Annotation& a = p.annotation;
  a.id = id;
  a.comparison = 2;
  a.pair = 5;
  a.polygon = changes::ParsePolygon("100,100 200,100 200,180 100,180");
  a.image_width = 352;
  a.image_height = 240;
  a.category = category;
  a.note = "a note with \"quotes\" & <tags>";
  a.severity = 2;
  a.place = {12.5, 140.25, 1.0};
  a.survey = "140616";
  a.frame_seq = 3249;
  p.lon_lat = {6.2175, 49.1039};
  p.image_file = "/data/140616/0003/0249.jpg";
  return p;
}

TEST(ExportWriters, PairsCsvParsesBack) {
  exports::ExportPair p{2, 0, "140616", "140707", 2619, 2630, "precise", "", 1234.5, 0.75};
  exports::ExportPair q = p;
  q.index = 1;
  q.labelled_quality = "coarse";
  const auto rows = labels::ParseCsv(exports::PairsCsv({p, q}), "pairs.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].fields[7], "labelled_quality");
  EXPECT_EQ(rows[1].fields, (std::vector<std::string>{"2", "0", "140616", "2619", "140707", "2630",
                                                      "precise", "", "1234.5", "0.75"}));
  EXPECT_EQ(rows[2].fields[7], "coarse");
}

TEST(ExportWriters, GeoJsonHasOneFeaturePerAnnotationInLonLat) {
  exports::PlacedAnnotation unplaced = Placed(8, "other");
  unplaced.lon_lat.setConstant(NAN);
  const auto doc =
      nlohmann::json::parse(exports::ChangesGeoJson({Placed(7, "fallen_tree"), unplaced}));
  EXPECT_EQ(doc["type"], "FeatureCollection");
  ASSERT_EQ(doc["features"].size(), 2u);
  const auto& f = doc["features"][0];
  EXPECT_EQ(f["geometry"]["type"], "Point");
  EXPECT_DOUBLE_EQ(f["geometry"]["coordinates"][0].get<double>(), 6.2175);
  EXPECT_DOUBLE_EQ(f["geometry"]["coordinates"][1].get<double>(), 49.1039);
  EXPECT_EQ(f["properties"]["category"], "fallen_tree");
  EXPECT_EQ(f["properties"]["note"], "a note with \"quotes\" & <tags>");
  EXPECT_EQ(f["properties"]["bbox"], nlohmann::json({100.0, 100.0, 100.0, 80.0}));
  EXPECT_TRUE(doc["features"][1]["geometry"].is_null());  // kept, not dropped
}

TEST(ExportWriters, CocoNamesImagesRegionsAndCategories) {
  exports::PlacedAnnotation other_frame = Placed(9, "beaver_dam");
  other_frame.annotation.frame_seq = 3250;
  const auto doc = nlohmann::json::parse(
      exports::ChangesCoco({Placed(7, "fallen_tree"), Placed(8, "erosion"), other_frame}));
  ASSERT_EQ(doc["images"].size(), 2u);  // two annotations share a frame
  EXPECT_EQ(doc["images"][0]["width"], 352);
  ASSERT_EQ(doc["annotations"].size(), 3u);
  const auto& a = doc["annotations"][0];
  EXPECT_EQ(a["segmentation"][0],
            nlohmann::json({100.0, 100.0, 200.0, 100.0, 200.0, 180.0, 100.0, 180.0}));
  EXPECT_DOUBLE_EQ(a["area"].get<double>(), 8000);
  EXPECT_EQ(doc["categories"].size(), 9u);  // the 8 defaults + beaver_dam
  const int id = doc["annotations"][2]["category_id"];
  EXPECT_EQ(doc["categories"][id - 1]["name"], "beaver_dam");
  EXPECT_EQ(doc["annotations"][2]["image_id"], 2);
}

TEST(ExportWriters, ReportIsOnePageWithItsImagesEmbedded) {
  TempDir dir;
  const std::string map = dir / "map.png";
  WriteTextFile(map, "\x89PNG fake");
  exports::ReportInput in;
  in.title = "Rivage <export>";
  in.map_png = map;
  in.changes.push_back({Placed(7, "fallen_tree"), "", "", ""});
  const std::string html = exports::ReportHtml(in);
  EXPECT_NE(html.find("<title>Rivage &lt;export&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64," + exports::Base64("\x89PNG fake")),
            std::string::npos);
  EXPECT_EQ(html.find("src=\"/"), std::string::npos);  // nothing outside the page
  EXPECT_NE(html.find("a note with &quot;quotes&quot; &amp; &lt;tags&gt;"), std::string::npos);
}

TEST(ExportWriters, Base64MatchesRfc4648) {
  EXPECT_EQ(exports::Base64(""), "");
  EXPECT_EQ(exports::Base64("f"), "Zg==");
  EXPECT_EQ(exports::Base64("fo"), "Zm8=");
  EXPECT_EQ(exports::Base64("foo"), "Zm9v");
  EXPECT_EQ(exports::Base64("foobar"), "Zm9vYmFy");
}

TEST(ExportWriters, MapAndCrops) {
  const cv::Mat map = exports::DrawChangeMap({{{0, 0}, {10, 5}, {20, 0}}}, {{10, 2}});
  EXPECT_EQ(map.size(), cv::Size(640, 480));
  const cv::Mat image(240, 352, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_EQ(exports::CropAround(image, {100, 100, 100, 80}, 24).size(), cv::Size(148, 128));
  EXPECT_EQ(exports::CropAround(image, {300, 200, 100, 80}, 24).size(),
            cv::Size(76, 64));  // clipped
}

}  // namespace
}  // namespace rivage
