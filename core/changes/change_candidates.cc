#include "core/changes/change_candidates.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/flow/dense_sift.h"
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

// The values of a CV_32F image at the usable pixels.
std::vector<double> UsableValues(const cv::Mat& m, const cv::Mat& usable) {
  std::vector<double> v;
  v.reserve(cv::countNonZero(usable));
  for (int y = 0; y < m.rows; ++y) {
    const uint8_t* u = usable.ptr<uint8_t>(y);
    const float* p = m.ptr<float>(y);
    for (int x = 0; x < m.cols; ++x) {
      if (u[x]) v.push_back(p[x]);
    }
  }
  return v;
}

// The season over the whole pair: a robust affine map of the target's channel onto the
// reference's (median and MAD over the usable pixels).
void NormaliseGlobally(const cv::Mat& r, const cv::Mat& usable, cv::Mat* w) {
  double mr, sr, mw, sw;
  RobustStats(UsableValues(r, usable), &mr, &sr);
  RobustStats(UsableValues(*w, usable), &mw, &sw);
  const double gain = sw > 1e-6 ? sr / sw : 1.0;
  w->convertTo(*w, CV_32F, gain, mr - gain * mw);
}

// The season around each pixel: the affine map that gives the target's channel the mean and
// standard deviation of the reference's over a window of usable pixels (box sums), its gain
// kept within [1/3, 3] so that a flat window does not blow noise up. Where a window holds
// too few usable pixels the global map stands.
void NormaliseLocally(const cv::Mat& r, const cv::Mat& usable, int window, cv::Mat* w) {
  cv::Mat global = w->clone();
  NormaliseGlobally(r, usable, &global);
  cv::Mat u;
  usable.convertTo(u, CV_32F, 1.0 / 255.0);
  const cv::Size box(window, window);
  auto sum = [&](const cv::Mat& m) {
    cv::Mat out;
    cv::boxFilter(m, out, CV_32F, box, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    return out;
  };
  const cv::Mat n = sum(u);
  const cv::Mat ru = r.mul(u), wu = w->mul(u);
  const cv::Mat sr = sum(ru), sw = sum(wu), srr = sum(ru.mul(r)), sww = sum(wu.mul(*w));
  const float min_n = 0.1f * window * window;
  for (int y = 0; y < r.rows; ++y) {
    const float* pn = n.ptr<float>(y);
    const float *psr = sr.ptr<float>(y), *psw = sw.ptr<float>(y);
    const float *psrr = srr.ptr<float>(y), *psww = sww.ptr<float>(y);
    const float* pg = global.ptr<float>(y);
    float* pw = w->ptr<float>(y);
    for (int x = 0; x < r.cols; ++x) {
      if (pn[x] < min_n) {
        pw[x] = pg[x];
        continue;
      }
      const float mr = psr[x] / pn[x], mw = psw[x] / pn[x];
      const float vr = std::max(psrr[x] / pn[x] - mr * mr, 0.0f);
      const float vw = std::max(psww[x] / pn[x] - mw * mw, 0.0f);
      const float gain = vw > 1e-8f ? std::clamp(std::sqrt(vr / vw), 1.0f / 3, 3.0f) : 1.0f;
      pw[x] = (pw[x] - mw) * gain + mr;
    }
  }
}

// Per pixel, the L1 distance between the dense SIFT descriptors of the two images at the same
// pixel: SIFT Flow's data term after the flow, which the season's colours barely move.
cv::Mat DescriptorResidual(const cv::Mat& reference, const cv::Mat& warped) {
  const flow::DenseSiftOptions options;
  const flow::SiftImage a = flow::ComputeDenseSift(reference, options, 1);
  const flow::SiftImage b = flow::ComputeDenseSift(warped, options, 1);
  cv::Mat out(reference.size(), CV_32F);
  for (int y = 0; y < out.rows; ++y) {
    float* p = out.ptr<float>(y);
    for (int x = 0; x < out.cols; ++x)
      p[x] = static_cast<float>(flow::SiftDistance(a.at(x, y), b.at(x, y)));
  }
  return out;
}

cv::Mat UsableArea(const cv::Mat& warped, const cv::Mat& shore_mask, double blur_sigma_px) {
  cv::Mat gray_w, usable;
  if (warped.channels() == 1) {
    gray_w = warped;
  } else {
    cv::cvtColor(warped, gray_w, cv::COLOR_BGR2GRAY);
  }
  usable = gray_w > 0;
  if (!shore_mask.empty()) usable &= shore_mask > 0;
  // A cell's edge pixels of the warp blur into black: erode the usable area by the blur.
  const int margin = static_cast<int>(std::ceil(2 * blur_sigma_px));
  if (margin > 0) {
    cv::erode(usable, usable,
              cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * margin + 1, 2 * margin + 1)));
  }
  return usable;
}

// Per pixel, the L2 distance between two float images of `channels` channels, smallest over
// shifts of `b` within the radius, the larger of that and the same with the roles swapped.
cv::Mat ShiftTolerantDistance(const cv::Mat& a, const cv::Mat& b, int radius, int step) {
  auto one_way = [&](const cv::Mat& fixed, const cv::Mat& moving) {
    cv::Mat padded, best, diff, sq, sum;
    cv::copyMakeBorder(moving, padded, radius, radius, radius, radius, cv::BORDER_REFLECT_101);
    std::vector<float> ones(fixed.channels(), 1.0f);
    const cv::Mat weights(1, fixed.channels(), CV_32F, ones.data());
    for (int dy = -radius; dy <= radius; dy += step) {
      for (int dx = -radius; dx <= radius; dx += step) {
        const cv::Mat shifted = padded(cv::Rect(radius + dx, radius + dy, fixed.cols, fixed.rows));
        cv::subtract(fixed, shifted, diff);
        cv::multiply(diff, diff, sq);
        if (sq.channels() > 1) {
          cv::transform(sq, sum, weights);
        } else {
          sum = sq;
        }
        if (best.empty()) {
          best = sum.clone();
        } else {
          best = cv::min(best, sum);
        }
      }
    }
    return best;
  };
  cv::Mat out = cv::max(one_way(a, b), one_way(b, a));
  cv::sqrt(out, out);
  return out;
}

// The per-pixel difference beyond the season: each residual in units of its median over the
// usable pixels, weighted.
cv::Mat Difference(const cv::Mat& reference, const cv::Mat& warped, const cv::Mat& usable,
                   const CandidateOptions& options) {
  cv::Mat lab_r = ToLab(reference, options.blur_sigma_px);
  cv::Mat lab_w = ToLab(warped, options.blur_sigma_px);
  std::vector<cv::Mat> ch_r, ch_w;
  cv::split(lab_r, ch_r);
  cv::split(lab_w, ch_w);
  for (int c = 0; c < 3; ++c) {
    if (options.photometric_window_px > 0) {
      NormaliseLocally(ch_r[c], usable, options.photometric_window_px, &ch_w[c]);
    } else {
      NormaliseGlobally(ch_r[c], usable, &ch_w[c]);
    }
  }
  cv::merge(ch_w, lab_w);
  auto in_typical_units = [&](const cv::Mat& m, double weight) {
    return cv::Mat(m * (weight / std::max(Median(UsableValues(m, usable)), 1e-6)));
  };
  cv::Mat d = cv::Mat::zeros(reference.size(), CV_32F);
  const int radius = options.shift_radius_px, step = options.shift_step_px;
  if (options.colour_weight > 0) {
    d += in_typical_units(ShiftTolerantDistance(lab_r, lab_w, radius, step), options.colour_weight);
  }
  if (options.structure_weight > 0) {
    d += in_typical_units(ShiftTolerantDistance(Gradient(lab_r), Gradient(lab_w), radius, step),
                          options.structure_weight);
  }
  if (options.descriptor_weight > 0) {
    d += in_typical_units(DescriptorResidual(reference, warped), options.descriptor_weight);
  }
  return d;
}

// Cells of the difference scored as robust z-scores among the pair's cells; those above the
// threshold joined 8-connected into regions, strongest first.
std::vector<ChangeCandidate> Regions(const cv::Mat& d, const cv::Mat& usable,
                                     const cv::Mat& consistency, const CandidateOptions& options) {
  const int cs = options.cell_px;
  const int gw = d.cols / cs, gh = d.rows / cs;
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
    if (z[i] > options.z_threshold && raw[i] > med * (1 + options.min_excess))
      hot.at<uint8_t>(static_cast<int>(i) / gw, i % gw) = 1;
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
  if (options.area_exponent != 0) {
    for (ChangeCandidate& c : out) c.score *= std::pow(c.cells, options.area_exponent);
  }
  std::sort(out.begin(), out.end(), [](const ChangeCandidate& a, const ChangeCandidate& b) {
    return a.score != b.score ? a.score > b.score : a.cells > b.cells;
  });
  if (static_cast<int>(out.size()) > options.max_per_pair) out.resize(options.max_per_pair);
  return out;
}

}  // namespace

void CandidateOptions::Check() const {
  RIVAGE_CHECK(cell_px >= 4, "CandidateOptions.cell_px must be at least 4");
  RIVAGE_CHECK(blur_sigma_px >= 0, "CandidateOptions.blur_sigma_px must be >= 0");
  RIVAGE_CHECK(min_usable_fraction > 0 && min_usable_fraction <= 1,
               "CandidateOptions.min_usable_fraction must be in (0, 1]");
  RIVAGE_CHECK(min_consistent_fraction >= 0 && min_consistent_fraction <= 1,
               "CandidateOptions.min_consistent_fraction must be in [0, 1]");
  RIVAGE_CHECK(photometric_window_px == 0 || photometric_window_px >= 3,
               "CandidateOptions.photometric_window_px must be 0 (global) or at least 3");
  RIVAGE_CHECK(colour_weight >= 0 && structure_weight >= 0 && descriptor_weight >= 0 &&
                   colour_weight + structure_weight + descriptor_weight > 0,
               "CandidateOptions: the colour, structure and descriptor weights must be >= 0, "
               "one of them positive");
  RIVAGE_CHECK(shift_radius_px >= 0 && shift_radius_px <= 64,
               "CandidateOptions.shift_radius_px must be in [0, 64]");
  RIVAGE_CHECK(shift_step_px >= 1, "CandidateOptions.shift_step_px must be at least 1");
  RIVAGE_CHECK(z_threshold > 0, "CandidateOptions.z_threshold must be positive");
  RIVAGE_CHECK(min_excess >= 0, "CandidateOptions.min_excess must be >= 0");
  RIVAGE_CHECK(area_exponent >= 0 && area_exponent <= 2,
               "CandidateOptions.area_exponent must be in [0, 2]");
  RIVAGE_CHECK(max_per_pair >= 1, "CandidateOptions.max_per_pair must be at least 1");
}

std::vector<ChangeCandidate> SuggestChanges(const cv::Mat& reference, const cv::Mat& warped,
                                            const cv::Mat& consistency, const cv::Mat& shore_mask,
                                            const CandidateOptions& options) {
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
  const cv::Mat usable = UsableArea(warped, shore_mask, options.blur_sigma_px);
  if (cv::countNonZero(usable) < options.cell_px * options.cell_px) return {};
  return Regions(Difference(reference, warped, usable, options), usable, consistency, options);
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
