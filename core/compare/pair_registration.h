#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "core/compare/quality.h"
#include "core/flow/local_search.h"
#include "core/flow/shore_mask.h"
#include "core/geometry/rigid3.h"
#include "core/survey/frame.h"

namespace rivage {
class Feedback;
struct Survey;
}  // namespace rivage
namespace rivage::slam {
struct SlamMap;
}  // namespace rivage::slam

namespace rivage::compare {

// Registration of one coarsely aligned pair (paper §6.2): the local search over frames near
// both candidates, then SIFT Flow on the chosen pair with the shore mask of A's frame and a
// forward-backward consistency check, then the quality guess.
struct PairRegistrationOptions {
  // The 25 candidate pairs (offsets 0, ±1.5, ±3 s on each side), top pyramid level only.
  flow::LocalSearchOptions local_search;
  // The final registration (full pyramid, consistency check on: threshold 1 px).
  flow::SiftFlowOptions flow;
  flow::ShoreMaskOptions mask;  // discs of r = 28 px around the SLAM shore landmarks
  bool use_mask = true;         // false, or no SLAM map of A: SIFT Flow without the shore bias
  // An offset's frame is the usable frame (image present, camera not moving) nearest in time,
  // if within this; offsets that land on a frame already taken are skipped.
  double max_time_gap_s = 1.6;
  QualityGuessOptions quality;
  PairRegistrationOptions();
  void Check() const;
};

// A's side and B's side of one registration. slam may be null (no mask then).
struct PairRegistrationSurvey {
  const Survey* survey = nullptr;
  const slam::SlamMap* slam = nullptr;
};

struct RegisteredPair {
  seq_t coarse_a_seq = 0;  // the coarse alignment's pair
  seq_t coarse_b_seq = 0;
  seq_t a_seq = 0;  // the frames the local search chose
  seq_t b_seq = 0;
  int candidates = 0;          // offset pairs tried by the local search
  double search_energy = 0.0;  // the chosen pair's top-level energy
  double energy = 0.0;         // full SIFT Flow energy of the final registration
  double normalized_energy = 0.0;
  double consistency = 0.0;  // forward-backward consistent share of the pixels
  double mask_share = 0.0;   // share of A's pixels in the shore mask (0: no mask)
  PairQuality quality = PairQuality::kMisaligned;
  double seconds = 0.0;
  cv::Mat image_a;          // A's chosen frame (BGR)
  cv::Mat warped;           // B's chosen frame warped onto it
  cv::Mat flow;             // CV_32FC2, A's pixels -> B
  cv::Mat consistency_map;  // CV_8U, 255 = consistent
  cv::Mat mask;             // CV_8U shore mask of A's frame (empty without)
};

// The world_from_camera of a frame of `survey` by SLAM when its map has that frame (the
// frame's own camera angles on SLAM's boat pose, interpolated in time between SLAM frames),
// else by its GPS and compass.
Rigid3d WorldFromCameraBySlam(const Survey& survey, const Frame& frame, const slam::SlamMap* slam);

// The shore mask of a frame of `survey` from its SLAM landmarks, at the survey camera's size;
// empty when there is no map or no landmark.
cv::Mat ShoreMaskOfFrame(const Survey& survey, const Frame& frame, const slam::SlamMap* slam,
                         const flow::ShoreMaskOptions& options);

// Index of the usable frame (image present, camera not moving) nearest in time to t within
// max_gap_s; -1 when none.
int NearestUsableFrame(const Survey& survey, double t, double max_gap_s);

// Throws rivage::Error when a_seq or b_seq is not a frame of its survey or when no offset pair
// has frames on both sides; rivage::Cancelled when cancelled.
RegisteredPair RegisterPair(const PairRegistrationSurvey& a, const PairRegistrationSurvey& b,
                            seq_t a_seq, seq_t b_seq, const PairRegistrationOptions& options,
                            Feedback* feedback = nullptr);

}  // namespace rivage::compare
