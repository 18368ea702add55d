#include "core/changes/change_candidates.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

namespace rivage {
namespace {

// A textured "shore" and its later view: the whole scene's colours moved (the season), plus,
// optionally, a new object planted in a square.
cv::Mat Scene(uint64_t seed) {
  cv::Mat image(240, 352, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, cv::Scalar(40, 60, 30), cv::Scalar(120, 180, 100));
  cv::GaussianBlur(image, image, cv::Size(), 2.0);
  return image;
}

cv::Mat Season(const cv::Mat& image) {
  cv::Mat out;
  image.convertTo(out, -1, 0.8, 25);  // darker contrast, brighter: another month's light
  return out;
}

const cv::Rect kObject(200, 96, 40, 32);

cv::Mat WithObject(const cv::Mat& image) {
  cv::Mat out = image.clone();
  cv::rectangle(out, kObject, cv::Scalar(30, 40, 200), cv::FILLED);  // a red boat
  return out;
}

TEST(ChangeCandidates, FindsThePlantedObjectAndNothingElse) {
  const cv::Mat reference = Scene(1);
  const cv::Mat warped = WithObject(Season(reference));
  const auto candidates =
      changes::SuggestChanges(reference, warped, {}, {}, changes::ChangeCandidateOptions());
  ASSERT_EQ(candidates.size(), 1u);
  const cv::Rect overlap = candidates[0].bbox & kObject;
  EXPECT_GT(overlap.area(), 0.6 * kObject.area()) << candidates[0].bbox;
  EXPECT_GT(candidates[0].score, changes::ChangeCandidateOptions().z_threshold);
}

TEST(ChangeCandidates, TheSeasonAloneIsNoChange) {
  const cv::Mat reference = Scene(2);
  EXPECT_TRUE(changes::SuggestChanges(reference, Season(reference), {}, {},
                                      changes::ChangeCandidateOptions())
                  .empty());
}

TEST(ChangeCandidates, OffTheShoreAndInconsistentCellsAreGated) {
  const cv::Mat reference = Scene(3);
  const cv::Mat warped = WithObject(Season(reference));
  cv::Mat mask(reference.size(), CV_8U, cv::Scalar(255));
  mask(kObject + cv::Size(32, 32) - cv::Point(16, 16)).setTo(0);  // the object is "water"
  // Off the shore: no candidate there (a random cell elsewhere may still stand out).
  for (const auto& c :
       changes::SuggestChanges(reference, warped, {}, mask, changes::ChangeCandidateOptions())) {
    EXPECT_TRUE((c.bbox & kObject).empty()) << c.bbox;
  }
  cv::Mat consistency(reference.size(), CV_8U, cv::Scalar(255));
  consistency(kObject + cv::Size(32, 32) - cv::Point(16, 16)).setTo(0);
  changes::CandidateOptions gate;
  gate.min_consistent_fraction = 0.3;  // the first version's gate (off by default)
  for (const auto& c : changes::SuggestChanges(reference, warped, consistency, {}, gate)) {
    EXPECT_TRUE((c.bbox & kObject).empty()) << c.bbox;
  }
  changes::CandidateOptions no_gate;
  const auto ungated = changes::SuggestChanges(reference, warped, consistency, {}, no_gate);
  ASSERT_FALSE(ungated.empty());
  EXPECT_GT((ungated[0].bbox & kObject).area(), 0.6 * kObject.area()) << ungated[0].bbox;
}

TEST(ChangeCandidates, WrongSizesAreClearErrors) {
  const cv::Mat reference = Scene(4);
  try {
    changes::SuggestChanges(reference, cv::Mat(10, 10, CV_8UC3), {}, {},
                            changes::ChangeCandidateOptions());
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "change candidates: warped is 10x10 (depth 0), expected 8-bit 352x240");
  }
  changes::ChangeCandidateOptions bad;
  bad.cell_px = 2;
  EXPECT_THROW(bad.Check(), Error);
}

TEST(ChangeCandidates, PlaceOfPixelUsesTheMapPointsDepth) {
  CameraModel camera;  // identity pose: camera at the origin looking along +z
  camera.k1 = camera.k2 = camera.p1 = camera.p2 = 0;
  const Eigen::Vector2d pixel(400, 300);
  const Eigen::Vector3d ray = camera.Unproject(pixel);
  std::vector<Eigen::Vector3d> points = {ray * 20.0, camera.Unproject({410, 300}) * 22.0,
                                         camera.Unproject({100, 100}) * 5.0};
  const Eigen::Vector3d place = changes::PlaceOfPixel(pixel, Rigid3d(), camera, points);
  EXPECT_NEAR(place.z(), 22.0, 1e-9);  // median of 20 and 22 (the upper one), the far point ignored
  const Eigen::Vector3d fallback =
      changes::PlaceOfPixel({600, 50}, Rigid3d(), camera, points, 40, 12);
  EXPECT_NEAR(fallback.z(), 12.0, 1e-9);
}

TEST(ChangeCandidates, RankingKeepsOneCandidatePerPlace) {
  std::vector<changes::ChangeCandidate> c(4);
  c[0].score = 5, c[0].place = {0, 0, 0}, c[0].pair = 0;
  c[1].score = 9, c[1].place = {1, 1, 0}, c[1].pair = 1;  // same place as 0, stronger
  c[2].score = 7, c[2].place = {20, 0, 0}, c[2].pair = 2;
  c[3].score = 6, c[3].pair = 3;  // no place: kept
  const auto ranked = changes::RankCandidates(c, 3.0, 0);
  ASSERT_EQ(ranked.size(), 3u);
  EXPECT_EQ(ranked[0].pair, 1);
  EXPECT_EQ(ranked[1].pair, 2);
  EXPECT_EQ(ranked[2].pair, 3);
  EXPECT_EQ(changes::RankCandidates(c, 3.0, 2).size(), 2u);
}

}  // namespace
}  // namespace rivage
