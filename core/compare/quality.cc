#include "core/compare/quality.h"

#include <cmath>

#include "core/util/error.h"

namespace rivage::compare {

void QualityGuessOptions::Check() const {
  RIVAGE_CHECK(precise_min_consistency >= 0 && precise_min_consistency <= 1,
               "quality guess: precise_min_consistency must be in [0, 1]");
  RIVAGE_CHECK(
      misaligned_max_consistency >= 0 && misaligned_max_consistency <= precise_min_consistency,
      "quality guess: misaligned_max_consistency must be in [0, precise_min_consistency]");
  RIVAGE_CHECK(precise_max_energy > 0, "quality guess: precise_max_energy must be > 0");
}

PairQuality GuessQuality(double normalized_energy, double consistency,
                         const QualityGuessOptions& options) {
  options.Check();
  const double c = consistency < 0 ? 0.0 : consistency;
  if (c < options.misaligned_max_consistency) return PairQuality::kMisaligned;
  if (c >= options.precise_min_consistency && normalized_energy <= options.precise_max_energy)
    return PairQuality::kPrecise;
  return PairQuality::kCoarse;
}

void TruthQualityOptions::Check() const {
  RIVAGE_CHECK(within_px > 0, "truth quality: within_px must be > 0");
  RIVAGE_CHECK(misaligned_max_share >= 0 && misaligned_max_share <= precise_min_share &&
                   precise_min_share <= 1,
               "truth quality: need 0 <= misaligned_max_share <= precise_min_share <= 1");
  RIVAGE_CHECK(min_known_share >= 0 && min_known_share <= 1,
               "truth quality: min_known_share must be in [0, 1]");
}

TruthQuality TruthQualityOf(const cv::Mat& flow, const cv::Mat& truth,
                            const TruthQualityOptions& options) {
  options.Check();
  RIVAGE_CHECK(flow.type() == CV_32FC2 && truth.type() == CV_32FC2,
               "truth quality: flows must be CV_32FC2");
  RIVAGE_CHECK(flow.size() == truth.size(), "truth quality: the flow and the truth differ in size");
  long known = 0, within = 0;
  const double r2 = options.within_px * options.within_px;
  for (int y = 0; y < flow.rows; ++y) {
    const cv::Vec2f* f = flow.ptr<cv::Vec2f>(y);
    const cv::Vec2f* t = truth.ptr<cv::Vec2f>(y);
    for (int x = 0; x < flow.cols; ++x) {
      if (!std::isfinite(t[x][0]) || !std::isfinite(t[x][1])) continue;
      ++known;
      const double du = f[x][0] - t[x][0], dv = f[x][1] - t[x][1];
      if (du * du + dv * dv <= r2) ++within;
    }
  }
  TruthQuality result;
  const double pixels = static_cast<double>(flow.total());
  result.known_share = pixels > 0 ? known / pixels : 0.0;
  result.share_within = known > 0 ? static_cast<double>(within) / known : 0.0;
  if (result.known_share < options.min_known_share ||
      result.share_within < options.misaligned_max_share) {
    result.quality = PairQuality::kMisaligned;
  } else if (result.share_within >= options.precise_min_share) {
    result.quality = PairQuality::kPrecise;
  } else {
    result.quality = PairQuality::kCoarse;
  }
  return result;
}

}  // namespace rivage::compare
