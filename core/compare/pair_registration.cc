#include "core/compare/pair_registration.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/core.hpp>

#include "core/flow/flow_tools.h"
#include "core/geometry/symphony_pose.h"
#include "core/slam/slam_result_reader.h"
#include "core/survey/frame_image.h"
#include "core/survey/survey.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage::compare {
namespace {

int FrameIndexOfSeq(const Survey& survey, seq_t seq) {
  for (size_t i = 0; i < survey.frames.size(); ++i) {
    if (survey.frames[i].seq == seq) return static_cast<int>(i);
  }
  throw Error(StringPrintf("survey %s: no frame with seq %lld", survey.id.c_str(),
                           static_cast<long long>(seq)));
}

bool Usable(const Frame& f) { return f.has_image() && (f.flags & kFlagCameraMoving) == 0; }

// SLAM frames farther apart than this in time are not interpolated between (a gap in the map).
constexpr double kMaxSlamInterpolationGapS = 10.0;

// A Feedback for a sub-step: its progress maps onto [begin, end] of the parent, and the
// parent's cancellation is copied into it at each report (the sub-step polls its own).
class SubFeedback {
 public:
  SubFeedback(Feedback* parent, double begin, double end)
      : parent_(parent), own_([this, begin, end](double f, const std::string& m) {
          parent_->SetProgress(begin + (end - begin) * f, m);
          if (parent_->IsCancelled()) own_.Cancel();
        }) {}
  // Null without a parent.
  Feedback* get() {
    if (parent_ == nullptr) return nullptr;
    if (parent_->IsCancelled()) own_.Cancel();
    return &own_;
  }

 private:
  Feedback* parent_;
  Feedback own_;
};

}  // namespace

PairRegistrationOptions::PairRegistrationOptions() {
  // The search ranks pairs by energy alone; the final registration checks consistency.
  local_search.full_pyramid = false;
  local_search.flow.consistency_threshold = 0;
}

void PairRegistrationOptions::Check() const {
  local_search.Check();
  flow.Check();
  mask.Check();
  quality.Check();
  RIVAGE_CHECK(max_time_gap_s > 0, "pair registration: max_time_gap_s must be > 0");
  RIVAGE_CHECK(!local_search.full_pyramid,
               "pair registration: the local search must stop at the top level (full_pyramid "
               "false); the final registration runs with the mask");
}

int NearestUsableFrame(const Survey& survey, double t, double max_gap_s) {
  const std::vector<Frame>& frames = survey.frames;
  // Frames are in time order (the importer flags those that are not; they are still searched).
  auto it = std::lower_bound(frames.begin(), frames.end(), t,
                             [](const Frame& f, double time) { return f.t < time; });
  int best = -1;
  double best_gap = max_gap_s;
  auto consider = [&](std::vector<Frame>::const_iterator f) {
    if (f < frames.begin() || f >= frames.end() || !Usable(*f)) return;
    const double gap = std::abs(f->t - t);
    if (gap <= best_gap) {
      best_gap = gap;
      best = static_cast<int>(f - frames.begin());
    }
  };
  // Walk outwards past unusable frames until the time gap exceeds the limit.
  for (auto f = it; f != frames.end() && f->t - t <= max_gap_s; ++f) {
    consider(f);
    if (Usable(*f)) break;
  }
  for (auto f = it; f != frames.begin();) {
    --f;
    if (t - f->t > max_gap_s) break;
    consider(f);
    if (Usable(*f)) break;
  }
  return best;
}

Rigid3d WorldFromCameraBySlam(const Survey& survey, const Frame& frame, const slam::SlamMap* slam) {
  if (slam == nullptr || slam->poses.empty()) return survey.WorldFromCamera(frame);
  const std::vector<slam::SlamPoseRow>& poses = slam->poses;
  auto it = std::lower_bound(poses.begin(), poses.end(), frame.t,
                             [](const slam::SlamPoseRow& p, double t) { return p.t < t; });
  Eigen::Vector3d position;
  double yaw = 0.0;
  if (it != poses.end() && (it->seq == frame.seq || std::abs(it->t - frame.t) < 1e-6)) {
    position = it->position;
    yaw = it->yaw;
  } else if (it == poses.begin() || it == poses.end() ||
             it->t - (it - 1)->t > kMaxSlamInterpolationGapS) {
    return survey.WorldFromCamera(frame);
  } else {
    const slam::SlamPoseRow& p0 = *(it - 1);
    const slam::SlamPoseRow& p1 = *it;
    const double w = (frame.t - p0.t) / (p1.t - p0.t);
    position = (1 - w) * p0.position + w * p1.position;
    yaw = p0.yaw + w * WrapAngle(p1.yaw - p0.yaw);
  }
  Rigid3d pose = SymphonyWorldFromCamera(position.x(), position.y(), yaw, frame.pan, frame.tilt);
  pose.translation.z() = position.z();
  return pose;
}

cv::Mat ShoreMaskOfFrame(const Survey& survey, const Frame& frame, const slam::SlamMap* slam,
                         const flow::ShoreMaskOptions& options) {
  if (slam == nullptr || slam->landmarks.empty()) return {};
  std::vector<Eigen::Vector3d> points;
  std::vector<LandmarkClass> classes;
  points.reserve(slam->landmarks.size());
  classes.reserve(slam->landmarks.size());
  for (const slam::SlamLandmarkRow& l : slam->landmarks) {
    points.push_back(l.point);
    classes.push_back(l.cls);
  }
  return flow::ShoreMaskFromLandmarks(points, classes, WorldFromCameraBySlam(survey, frame, slam),
                                      survey.camera, options);
}

RegisteredPair RegisterPair(const PairRegistrationSurvey& a, const PairRegistrationSurvey& b,
                            seq_t a_seq, seq_t b_seq, const PairRegistrationOptions& options,
                            Feedback* feedback) {
  options.Check();
  RIVAGE_CHECK(a.survey != nullptr && b.survey != nullptr, "pair registration: no survey");
  Timer timer;
  const PairRegistrationSurvey* sides[2] = {&a, &b};
  const int centre[2] = {FrameIndexOfSeq(*a.survey, a_seq), FrameIndexOfSeq(*b.survey, b_seq)};
  // Per side and offset, the frame it shows (-1: none, or one an earlier offset took).
  const std::vector<double>& offsets = options.local_search.offsets_s;
  std::vector<int> chosen[2];
  for (int which = 0; which < 2; ++which) {
    const Survey& s = *sides[which]->survey;
    for (double offset : offsets) {
      int index = NearestUsableFrame(s, s.frames[centre[which]].t + offset, options.max_time_gap_s);
      if (std::find(chosen[which].begin(), chosen[which].end(), index) != chosen[which].end())
        index = -1;
      chosen[which].push_back(index);
    }
  }
  std::map<std::pair<int, double>, int> frame_of;  // (which, offset) -> frame index
  std::vector<cv::Mat> images[2];
  for (int which = 0; which < 2; ++which) {
    for (size_t k = 0; k < offsets.size(); ++k) {
      const int index = chosen[which][k];
      images[which].push_back(
          index < 0 ? cv::Mat()
                    : LoadFrameImage(*sides[which]->survey, sides[which]->survey->frames[index]));
      frame_of[{which, offsets[k]}] = index;
    }
  }
  if (feedback != nullptr) feedback->SetProgress(0.05, "local search");
  SubFeedback search_feedback(feedback, 0.05, 0.35);
  const flow::LocalSearchResult search = flow::LocalSearch(
      [&](int which, double offset) {
        const auto k = std::find(offsets.begin(), offsets.end(), offset) - offsets.begin();
        return images[which][k];
      },
      options.local_search, search_feedback.get());
  if (feedback != nullptr) feedback->ThrowIfCancelled();
  const flow::LocalSearchPair& best = search.pairs[search.best];
  const Frame& fa = a.survey->frames[frame_of.at({0, best.offset1_s})];
  const Frame& fb = b.survey->frames[frame_of.at({1, best.offset2_s})];

  RegisteredPair pair;
  pair.coarse_a_seq = a_seq;
  pair.coarse_b_seq = b_seq;
  pair.a_seq = fa.seq;
  pair.b_seq = fb.seq;
  pair.candidates = static_cast<int>(search.pairs.size());
  pair.search_energy = best.energy;
  pair.image_a = search.image1;
  if (options.use_mask) pair.mask = ShoreMaskOfFrame(*a.survey, fa, a.slam, options.mask);
  if (!pair.mask.empty() && pair.mask.size() != pair.image_a.size()) {
    throw Error(StringPrintf("survey %s: camera is %dx%d but frame %lld's image is %dx%d",
                             a.survey->id.c_str(), pair.mask.cols, pair.mask.rows,
                             static_cast<long long>(fa.seq), pair.image_a.cols, pair.image_a.rows));
  }
  pair.mask_share = pair.mask.empty()
                        ? 0.0
                        : cv::countNonZero(pair.mask) / static_cast<double>(pair.mask.total());
  if (feedback != nullptr) feedback->SetProgress(0.35, "SIFT Flow with the shore mask");
  SubFeedback flow_feedback(feedback, 0.35, 0.95);
  const flow::SiftFlowResult flow = flow::ComputeSiftFlow(search.image1, search.image2, pair.mask,
                                                          options.flow, flow_feedback.get());
  if (feedback != nullptr) feedback->ThrowIfCancelled();
  pair.energy = flow.energy;
  pair.normalized_energy = flow.normalized_energy;
  pair.consistency = std::max(0.0, flow.consistent_fraction);
  pair.flow = flow.flow;
  pair.consistency_map = flow.consistency;
  pair.warped = flow::WarpByFlow(search.image2, flow.flow);
  pair.quality = GuessQuality(pair.normalized_energy, flow.consistent_fraction, options.quality);
  pair.seconds = timer.ElapsedSeconds();
  if (feedback != nullptr) feedback->SetProgress(1.0, "registered");
  return pair;
}

}  // namespace rivage::compare
