#include "core/changes/change_candidates.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::changes {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  return v[mid];
}

// Median and scaled MAD (σ of a normal sample).
void RobustStats(const std::vector<double>& v, double* median, double* sigma) {
  *median = Median(v);
  std::vector<double> dev(v.size());
  for (size_t i = 0; i < v.size(); ++i) dev[i] = std::abs(v[i] - *median);
  *sigma = 1.4826 * Median(dev);
}

cv::Mat ToLab(const cv::Mat& image, double sigma) {
  cv::Mat bgr;
  if (image.channels() == 1) {
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  } else {
    bgr = image;
  }
  cv::Mat f, lab;
  bgr.convertTo(f, CV_32F, 1.0 / 255.0);
  if (sigma > 0) cv::GaussianBlur(f, f, cv::Size(), sigma);
  cv::cvtColor(f, lab, cv::COLOR_BGR2Lab);
  return lab;
}

// Gradient magnitude of the L channel.
cv::Mat Gradient(const cv::Mat& lab) {
  cv::Mat l, gx, gy, mag;
  cv::extractChannel(lab, l, 0);
  cv::Sobel(l, gx, CV_32F, 1, 0);
  cv::Sobel(l, gy, CV_32F, 0, 1);
  cv::magnitude(gx, gy, mag);
  return mag;
}

}  // namespace

void ChangeCandidateOptions::Check() const {
  RIVAGE_CHECK(cell_px >= 4, "ChangeCandidateOptions.cell_px must be at least 4");
  RIVAGE_CHECK(blur_sigma_px >= 0, "ChangeCandidateOptions.blur_sigma_px must be >= 0");
  RIVAGE_CHECK(min_usable_fraction > 0 && min_usable_fraction <= 1,
               "ChangeCandidateOptions.min_usable_fraction must be in (0, 1]");
  RIVAGE_CHECK(min_consistent_fraction >= 0 && min_consistent_fraction <= 1,
               "ChangeCandidateOptions.min_consistent_fraction must be in [0, 1]");
  RIVAGE_CHECK(z_threshold > 0, "ChangeCandidateOptions.z_threshold must be positive");
  RIVAGE_CHECK(structure_weight >= 0, "ChangeCandidateOptions.structure_weight must be >= 0");
  RIVAGE_CHECK(max_per_pair >= 1, "ChangeCandidateOptions.max_per_pair must be at least 1");
}

std::vector<ChangeCandidate> SuggestChanges(const cv::Mat& reference, const cv::Mat& warped,
                                            const cv::Mat& consistency, const cv::Mat& shore_mask,
                                            const ChangeCandidateOptions& options) {
  options.Check();
  const cv::Size size = reference.size();
  auto check_size = [&](const cv::Mat& m, const char* name, bool optional) {
    if (optional && m.empty()) return;
    if (m.size() != size || m.depth() != CV_8U) {
      throw Error(StringPrintf("change candidates: %s is %dx%d (depth %d), expected 8-bit %dx%d",
                               name, m.cols, m.rows, m.depth(), size.width, size.height));
    }
  };
  check_size(reference, "reference", false);
  check_size(warped, "warped", false);
  check_size(consistency, "consistency", true);
  check_size(shore_mask, "shore mask", true);

  // Usable: inside the warp (not black) and on the shore.
  cv::Mat gray_w, usable;
  if (warped.channels() == 1) {
    gray_w = warped;
  } else {
    cv::cvtColor(warped, gray_w, cv::COLOR_BGR2GRAY);
  }
  usable = gray_w > 0;
  if (!shore_mask.empty()) usable &= shore_mask > 0;
  // A cell's edge pixels of the warp blur into black: erode the usable area by the blur.
  const int margin = static_cast<int>(std::ceil(2 * options.blur_sigma_px));
  if (margin > 0) {
    cv::erode(usable, usable,
              cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * margin + 1, 2 * margin + 1)));
  }
  const int n_usable = cv::countNonZero(usable);
  if (n_usable < options.cell_px * options.cell_px) return {};

  cv::Mat lab_r = ToLab(reference, options.blur_sigma_px);
  cv::Mat lab_w = ToLab(warped, options.blur_sigma_px);
  // The season: a robust affine map of each channel of the target onto the reference.
  std::vector<cv::Mat> ch_r, ch_w;
  cv::split(lab_r, ch_r);
  cv::split(lab_w, ch_w);
  for (int c = 0; c < 3; ++c) {
    std::vector<double> vr, vw;
    vr.reserve(n_usable);
    vw.reserve(n_usable);
    for (int y = 0; y < size.height; ++y) {
      const uint8_t* u = usable.ptr<uint8_t>(y);
      const float* r = ch_r[c].ptr<float>(y);
      const float* w = ch_w[c].ptr<float>(y);
      for (int x = 0; x < size.width; ++x) {
        if (u[x]) {
          vr.push_back(r[x]);
          vw.push_back(w[x]);
        }
      }
    }
    double mr, sr, mw, sw;
    RobustStats(vr, &mr, &sr);
    RobustStats(vw, &mw, &sw);
    const double gain = sw > 1e-6 ? sr / sw : 1.0;
    ch_w[c].convertTo(ch_w[c], CV_32F, gain, mr - gain * mw);
  }
  cv::merge(ch_w, lab_w);

  cv::Mat diff_lab = lab_r - lab_w, colour;
  {
    std::vector<cv::Mat> d;
    cv::split(diff_lab, d);
    cv::Mat sq = d[0].mul(d[0]) + d[1].mul(d[1]) + d[2].mul(d[2]);
    cv::sqrt(sq, colour);
  }
  cv::Mat structure = cv::abs(Gradient(lab_r) - Gradient(lab_w));
  // Each difference in units of its own typical value over the usable pixels.
  auto typical = [&](const cv::Mat& m) {
    std::vector<double> v;
    v.reserve(n_usable);
    for (int y = 0; y < size.height; ++y) {
      const uint8_t* u = usable.ptr<uint8_t>(y);
      const float* p = m.ptr<float>(y);
      for (int x = 0; x < size.width; ++x) {
        if (u[x]) v.push_back(p[x]);
      }
    }
    return std::max(Median(std::move(v)), 1e-6);
  };
  cv::Mat d =
      colour / typical(colour) + structure * (options.structure_weight / typical(structure));

  // Cells.
  const int cs = options.cell_px;
  const int gw = size.width / cs, gh = size.height / cs;
  if (gw == 0 || gh == 0) return {};
  std::vector<double> raw(gw * gh, NAN);
  std::vector<double> kept;
  for (int gy = 0; gy < gh; ++gy) {
    for (int gx = 0; gx < gw; ++gx) {
      int n = 0, consistent = 0;
      double sum = 0;
      for (int y = gy * cs; y < (gy + 1) * cs; ++y) {
        const uint8_t* u = usable.ptr<uint8_t>(y);
        const uint8_t* k = consistency.empty() ? nullptr : consistency.ptr<uint8_t>(y);
        const float* p = d.ptr<float>(y);
        for (int x = gx * cs; x < (gx + 1) * cs; ++x) {
          if (!u[x]) continue;
          ++n;
          sum += p[x];
          if (k != nullptr && k[x]) ++consistent;
        }
      }
      if (n < options.min_usable_fraction * cs * cs) continue;
      if (!consistency.empty() && consistent < options.min_consistent_fraction * n) continue;
      raw[gy * gw + gx] = sum / n;
      kept.push_back(sum / n);
    }
  }
  if (kept.size() < 4) return {};
  double med, sigma;
  RobustStats(kept, &med, &sigma);
  sigma = std::max(sigma, 1e-3 * std::max(med, 1e-6));
  std::vector<double> z(raw.size(), NAN);
  cv::Mat hot = cv::Mat::zeros(gh, gw, CV_8U);
  for (size_t i = 0; i < raw.size(); ++i) {
    if (std::isnan(raw[i])) continue;
    z[i] = (raw[i] - med) / sigma;
    if (z[i] > options.z_threshold) hot.at<uint8_t>(static_cast<int>(i) / gw, i % gw) = 1;
  }
  cv::Mat components;
  const int n_components = cv::connectedComponents(hot, components, 8, CV_32S);
  std::vector<ChangeCandidate> out(std::max(0, n_components - 1));
  for (int gy = 0; gy < gh; ++gy) {
    for (int gx = 0; gx < gw; ++gx) {
      const int c = components.at<int>(gy, gx);
      if (c == 0) continue;
      ChangeCandidate& cand = out[c - 1];
      const cv::Rect cell(gx * cs, gy * cs, cs, cs);
      cand.bbox = cand.cells == 0 ? cell : (cand.bbox | cell);
      cand.score = std::max(cand.score, z[gy * gw + gx]);
      ++cand.cells;
    }
  }
  std::sort(out.begin(), out.end(), [](const ChangeCandidate& a, const ChangeCandidate& b) {
    return a.score != b.score ? a.score > b.score : a.cells > b.cells;
  });
  if (static_cast<int>(out.size()) > options.max_per_pair) out.resize(options.max_per_pair);
  return out;
}

Eigen::Vector3d PlaceOfPixel(const Eigen::Vector2d& pixel, const Rigid3d& world_from_camera,
                             const CameraModel& camera,
                             const std::vector<Eigen::Vector3d>& map_points, double radius_px,
                             double fallback_depth_m) {
  const Rigid3d camera_from_world = world_from_camera.Inverse();
  std::vector<double> depths;
  for (const Eigen::Vector3d& p : map_points) {
    const Eigen::Vector3d pc = camera_from_world * p;
    if (pc.z() <= 0.5) continue;
    Eigen::Vector2d uv;
    if (!camera.Project(pc, &uv)) continue;
    if ((uv - pixel).norm() <= radius_px) depths.push_back(pc.z());
  }
  const double depth = depths.empty() ? fallback_depth_m : Median(depths);
  return world_from_camera * (camera.Unproject(pixel) * depth);
}

std::vector<ChangeCandidate> RankCandidates(std::vector<ChangeCandidate> candidates,
                                            double merge_distance_m, int top) {
  std::stable_sort(
      candidates.begin(), candidates.end(),
      [](const ChangeCandidate& a, const ChangeCandidate& b) { return a.score > b.score; });
  std::vector<ChangeCandidate> out;
  for (const ChangeCandidate& c : candidates) {
    if (top > 0 && static_cast<int>(out.size()) >= top) break;
    bool duplicate = false;
    if (c.place.allFinite()) {
      for (const ChangeCandidate& o : out) {
        const Eigen::Vector2d dxy = (o.place - c.place).head<2>();
        if (o.place.allFinite() && dxy.norm() < merge_distance_m) {
          duplicate = true;
          break;
        }
      }
    }
    if (!duplicate) out.push_back(c);
  }
  return out;
}

}  // namespace rivage::changes
