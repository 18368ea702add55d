#include "core/slam/feature_tracker.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/util/error.h"

namespace rivage::slam {

struct FeatureTracker::Impl {
  TrackerOptions options;
  cv::Mat previous;
  // Image pyramids (with derivatives) of the previous and current image, built once each.
  std::vector<cv::Mat> previous_pyramid;
  std::vector<cv::Mat> current_pyramid;
  // Work buffers kept between images (allocating them per image costs page faults).
  cv::Mat response;
  cv::Mat dilated;
  std::vector<FeatureTrack> finished;
  std::vector<FeatureTrack> live;
  track_t next_id = 0;

  void EndLiveTracks() {
    for (FeatureTrack& track : live) finished.push_back(std::move(track));
    live.clear();
  }

  void Track(int frame, const cv::Mat& gray);
  void Detect(int frame, const cv::Mat& gray);
};

void FeatureTracker::Impl::Track(int frame, const cv::Mat& gray) {
  if (live.empty()) return;
  std::vector<cv::Point2f> from, to, back;
  from.reserve(live.size());
  for (const FeatureTrack& track : live) {
    const Eigen::Vector2d& p = track.observations.back().pixel;
    from.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  const cv::Size window(options.klt_window, options.klt_window);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
  std::vector<uchar> status_forward, status_backward;
  std::vector<float> errors;
  cv::calcOpticalFlowPyrLK(previous_pyramid, current_pyramid, from, to, status_forward, errors,
                           window, options.klt_levels, criteria);
  back = from;  // the starting guess for tracking back
  cv::calcOpticalFlowPyrLK(current_pyramid, previous_pyramid, to, back, status_backward, errors,
                           window, options.klt_levels, criteria, cv::OPTFLOW_USE_INITIAL_FLOW);
  const float border = static_cast<float>(options.border_px);
  auto good = [&](size_t i) {
    const cv::Point2f& p = to[i];
    const bool inside = p.x >= border && p.y >= border && p.x < gray.cols - 1 - border &&
                        p.y < gray.rows - 1 - border;
    const double fb = std::hypot(back[i].x - from[i].x, back[i].y - from[i].y);
    return status_forward[i] && status_backward[i] && inside &&
           fb <= options.max_forward_backward_px;
  };
  std::vector<char> ok(live.size());
  std::vector<float> shifts;
  for (size_t i = 0; i < live.size(); ++i) {
    ok[i] = good(i);
    if (ok[i]) shifts.push_back(to[i].x - from[i].x);
  }
  // Far steps (seconds between frames, a sideways camera): near features move farther than
  // KLT's pyramid reaches from a zero start. Those that failed are tried again starting at
  // larger horizontal shifts, in the direction the tracked ones moved.
  if (options.retry_shift_factors.size() > 0 && shifts.size() >= 10 &&
      shifts.size() < live.size()) {
    std::sort(shifts.begin(), shifts.end());
    const float median = shifts[shifts.size() / 2];
    const float extreme = median >= 0 ? shifts[shifts.size() * 9 / 10] : shifts[shifts.size() / 10];
    for (double factor : options.retry_shift_factors) {
      std::vector<size_t> failed;
      std::vector<cv::Point2f> from2, to2, back2;
      for (size_t i = 0; i < live.size(); ++i) {
        if (ok[i]) continue;
        failed.push_back(i);
        from2.push_back(from[i]);
        to2.push_back(from[i] + cv::Point2f(static_cast<float>(factor * extreme), 0.0f));
      }
      if (failed.empty()) break;
      std::vector<uchar> f2, b2;
      cv::calcOpticalFlowPyrLK(previous_pyramid, current_pyramid, from2, to2, f2, errors, window,
                               options.klt_levels, criteria, cv::OPTFLOW_USE_INITIAL_FLOW);
      back2 = from2;
      cv::calcOpticalFlowPyrLK(current_pyramid, previous_pyramid, to2, back2, b2, errors, window,
                               options.klt_levels, criteria, cv::OPTFLOW_USE_INITIAL_FLOW);
      for (size_t k = 0; k < failed.size(); ++k) {
        const size_t i = failed[k];
        to[i] = to2[k];
        back[i] = back2[k];
        status_forward[i] = f2[k];
        status_backward[i] = b2[k];
        ok[i] = good(i);
      }
    }
  }
  std::vector<FeatureTrack> kept;
  kept.reserve(live.size());
  for (size_t i = 0; i < live.size(); ++i) {
    const cv::Point2f& p = to[i];
    if (ok[i]) {
      live[i].observations.push_back({frame, Eigen::Vector2d(p.x, p.y)});
      kept.push_back(std::move(live[i]));
    } else {
      finished.push_back(std::move(live[i]));
    }
  }
  live = std::move(kept);
}

void FeatureTracker::Impl::Detect(int frame, const cv::Mat& gray) {
  if (static_cast<int>(live.size()) >= options.max_features) return;
  const int rows = options.grid_rows, cols = options.grid_cols;
  const double cell_w = static_cast<double>(gray.cols) / cols;
  const double cell_h = static_cast<double>(gray.rows) / rows;
  auto cell_of = [&](double x, double y) {
    const int c = std::clamp(static_cast<int>(x / cell_w), 0, cols - 1);
    const int r = std::clamp(static_cast<int>(y / cell_h), 0, rows - 1);
    return r * cols + c;
  };
  std::vector<int> occupancy(rows * cols, 0);
  for (const FeatureTrack& track : live) {
    const Eigen::Vector2d& p = track.observations.back().pixel;
    ++occupancy[cell_of(p.x(), p.y())];
  }

  // Harris response over the whole image, so the threshold is the same for every cell: a
  // cell of flat sky or water gets no corner at all.
  cv::cornerHarris(gray, response, options.harris_block_size, 3, options.harris_k);
  double max_response = 0.0;
  cv::minMaxLoc(response, nullptr, &max_response);
  if (max_response <= 0.0) return;
  const float threshold = static_cast<float>(options.harris_quality * max_response);
  cv::dilate(response, dilated, cv::Mat());

  struct Candidate {
    float score;
    int x, y, cell;
  };
  std::vector<Candidate> candidates;
  const int b = std::max(options.border_px, options.harris_block_size);
  for (int y = b; y < gray.rows - b; ++y) {
    const float* r = response.ptr<float>(y);
    const float* d = dilated.ptr<float>(y);
    for (int x = b; x < gray.cols - b; ++x) {
      if (r[x] > threshold && r[x] >= d[x]) {
        const int cell = cell_of(x, y);
        if (occupancy[cell] == 0) candidates.push_back({r[x], x, y, cell});
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& c) { return a.score > c.score; });

  // Fill empty cells with their strongest corners, a few per cell so the features stay
  // spread, keeping min_distance from each other and from live tracks; when that leaves the
  // budget unspent (flat sky and water give no corners), textured cells take more, up to
  // max_per_cell.
  const int per_cell = std::max(
      1, static_cast<int>(std::ceil(static_cast<double>(options.max_features) / (rows * cols))));
  std::vector<int> added(rows * cols, 0);
  std::vector<cv::Point2f> taken;
  for (const FeatureTrack& track : live) {
    const Eigen::Vector2d& p = track.observations.back().pixel;
    taken.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  const double min_d2 = options.min_distance_px * options.min_distance_px;
  int total = static_cast<int>(live.size());
  std::vector<bool> used(candidates.size(), false);
  for (const int cap : {per_cell, std::max(per_cell, options.max_per_cell)}) {
    for (size_t k = 0; k < candidates.size(); ++k) {
      const Candidate& c = candidates[k];
      if (total >= options.max_features) break;
      if (used[k] || added[c.cell] >= cap) continue;
      bool far_enough = true;
      for (const cv::Point2f& p : taken) {
        const double dx = p.x - c.x, dy = p.y - c.y;
        if (dx * dx + dy * dy < min_d2) {
          far_enough = false;
          break;
        }
      }
      if (!far_enough) continue;
      used[k] = true;
      taken.emplace_back(static_cast<float>(c.x), static_cast<float>(c.y));
      ++added[c.cell];
      ++total;
      FeatureTrack track;
      track.id = next_id++;
      track.observations.push_back({frame, Eigen::Vector2d(c.x, c.y)});
      live.push_back(std::move(track));
    }
  }
}

FeatureTracker::FeatureTracker(const TrackerOptions& options) : impl_(std::make_unique<Impl>()) {
  options.Check();
  impl_->options = options;
}

FeatureTracker::~FeatureTracker() = default;

void FeatureTracker::AddImage(int frame, const cv::Mat& gray, bool new_segment) {
  RIVAGE_CHECK(!gray.empty() && gray.type() == CV_8UC1,
               "feature tracker: expects an 8-bit grayscale image");
  const cv::Size window(impl_->options.klt_window, impl_->options.klt_window);
  cv::buildOpticalFlowPyramid(gray, impl_->current_pyramid, window, impl_->options.klt_levels);
  if (new_segment || impl_->previous.empty() || impl_->previous.size() != gray.size()) {
    impl_->EndLiveTracks();
  } else {
    impl_->Track(frame, gray);
  }
  impl_->Detect(frame, gray);
  gray.copyTo(impl_->previous);
  std::swap(impl_->previous_pyramid, impl_->current_pyramid);
}

int FeatureTracker::LiveTracks() const { return static_cast<int>(impl_->live.size()); }

std::vector<FeatureTrack> FeatureTracker::Finish() {
  impl_->EndLiveTracks();
  std::vector<FeatureTrack> out = std::move(impl_->finished);
  impl_->finished.clear();
  impl_->previous.release();
  impl_->previous_pyramid.clear();
  impl_->current_pyramid.clear();
  std::sort(out.begin(), out.end(),
            [](const FeatureTrack& a, const FeatureTrack& b) { return a.id < b.id; });
  return out;
}

}  // namespace rivage::slam
