#pragma once

#include <memory>
#include <vector>

#include "core/slam/slam_options.h"
#include "core/slam/slam_types.h"

namespace cv {
class Mat;
}

namespace rivage::slam {

// The front end of paper §5.1: up to max_features Harris corners spread over a grid of
// cells, tracked from image to image with pyramidal Lucas-Kanade for as long as they pass a
// forward-backward check; cells left empty get new corners. Feed images in frame order.
class FeatureTracker {
 public:
  explicit FeatureTracker(const TrackerOptions& options);
  ~FeatureTracker();
  FeatureTracker(const FeatureTracker&) = delete;
  FeatureTracker& operator=(const FeatureTracker&) = delete;

  // `gray` is the 8-bit single-channel image of SlamFrame `frame`. `new_segment` ends every
  // live track first (camera panned, gap in the survey).
  void AddImage(int frame, const cv::Mat& gray, bool new_segment);

  // Corners currently tracked (for tests and progress).
  int LiveTracks() const;

  // Every track so far, ids ascending; the tracker is empty afterwards.
  std::vector<FeatureTrack> Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rivage::slam
