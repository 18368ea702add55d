#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/changes/annotation.h"
#include "core/changes/change_candidates.h"
#include "core/geometry/rigid3.h"

namespace rivage {
class Feedback;
struct Survey;
}  // namespace rivage
namespace rivage::slam {
struct SlamMap;
}  // namespace rivage::slam
namespace rivage::project {
class Project;
}  // namespace rivage::project

namespace rivage::exports {

// What the labelling commands and the GUI need of a comparison besides its rows: its two
// surveys (loaded from their folders), their SLAM maps when there are, and the geographic
// conversion of their local frame.
class ComparisonScene {
 public:
  ComparisonScene(project::Project& project, int64_t comparison);
  ~ComparisonScene();

  const Survey& a() const;
  const Survey& b() const;
  // The survey of image 'a' or 'b', and its frame with this seq (throws when absent).
  const Survey& survey(char image) const;
  // The 3D place (local metres) of a pixel of frame `seq` of image 'a' or 'b' (PlaceOfPixel
  // with the SLAM pose and shore map; GPS/compass pose and a 12 m depth without SLAM).
  Eigen::Vector3d PlaceOf(char image, int64_t seq, const Eigen::Vector2d& pixel) const;
  // Where a local point appears in frame `seq` of image 'a' or 'b' (pixels), the same pose as
  // PlaceOf; nullopt when it is behind the camera, outside the image or further than
  // max_depth_m (the shore beyond is hidden by what is nearer).
  std::optional<Eigen::Vector2d> PixelOf(char image, int64_t seq, const Eigen::Vector3d& place,
                                         double max_depth_m = 60.0) const;
  // An annotation's outline in frame `seq` of image 'a' or 'b', in pixels of that frame's
  // camera: its own polygon on its own frame, else its polygon reprojected from its frame
  // through its place (changes::ReprojectPolygon, the poses as PlaceOf's). Empty when hidden
  // there (the place behind the camera or further than max_depth_m, nothing in the image);
  // nullopt when its frame is of neither survey of this comparison (no pose to start from).
  std::optional<std::vector<Eigen::Vector2d>> OutlineIn(const changes::Annotation& annotation,
                                                        char image, int64_t seq,
                                                        double max_depth_m = 60.0) const;
  // (lon, lat) of a local point.
  Eigen::Vector2d LonLat(const Eigen::Vector3d& place) const;

 private:
  Rigid3d WorldFromCamera(char image, int64_t seq) const;
  struct State;
  std::unique_ptr<State> state_;
};

// Candidates of every registered pair of a comparison (SuggestChanges on the pair's files in
// the project's cache), boxes in pixels of the reference frame, placed, ranked with one per
// place (RankCandidates, merge_distance_m), stored in the project (replacing the open ones of
// an earlier run) and returned, strongest first.
struct ComparisonChangesOptions {
  changes::ChangeCandidateOptions candidates;
  // A place seen by several pairs counts once, in its strongest view: candidates placed
  // within this distance of a stronger one are dropped (5 m: the changes planted 9 m apart
  // are told apart, and a place's estimates from consecutive pairs, which scatter by a few
  // metres along the ray, merge; the first version: 3 m).
  double merge_distance_m = 5.0;
  // Gate the cells by the pair's shore mask. Off: on three simulated comparisons the mask
  // (SLAM shore points as discs) cut the planted changes at the water line out more often
  // than it removed false candidates (docs/changes.md).
  bool use_shore_mask = false;
  void Check() const;
};
std::vector<changes::ChangeCandidate> SuggestComparisonChanges(
    project::Project& project, int64_t comparison, const ComparisonChangesOptions& options,
    Feedback* feedback = nullptr);
// The same candidates, ranked with one per place (ids 0), without storing them: works on a
// read-only project (for evaluations).
std::vector<changes::ChangeCandidate> ComputeComparisonChanges(
    project::Project& project, int64_t comparison, const ComparisonChangesOptions& options,
    Feedback* feedback = nullptr);

// Stores a change annotation of a registered pair, as `rivage-cli annotate` and the
// workstation make it: its frame (the pair's a_seq or b_seq by `image`), the frame image's
// size when not given, and its 3D place (ComparisonScene::PlaceOf the polygon's bounding box
// centre). `scene` (of annotation.comparison) saves loading the surveys again; null loads
// them. Validates (ValidateAnnotation); returns the id. Throws rivage::Error naming what is
// wrong (unknown pair, point outside the image, ...).
int64_t AnnotatePair(project::Project& project, changes::Annotation annotation,
                     const ComparisonScene* scene = nullptr);
// The annotation AnnotatePair would store (frame, image size, place filled, validated), not
// stored: the GUI stores it through its undo stack.
changes::Annotation PrepareAnnotation(project::Project& project, changes::Annotation annotation,
                                      const ComparisonScene* scene = nullptr);

// Accepts suggested candidate `candidate` (its id, as `changes --json` prints it) of
// `comparison`: an annotation of its box (a rectangle on its image of its pair) with the
// category, note, severity and author of `details`, and the candidate marked accepted, in one
// transaction. Returns the annotation's id. Throws rivage::Error when the comparison has no
// such candidate.
int64_t AcceptCandidate(project::Project& project, int64_t comparison, int64_t candidate,
                        changes::Annotation details, const ComparisonScene* scene = nullptr);
// The annotation AcceptCandidate would store (its `candidate` set), not stored.
changes::Annotation PrepareAcceptance(project::Project& project, int64_t comparison,
                                      int64_t candidate, changes::Annotation details,
                                      const ComparisonScene* scene = nullptr);

// `rivage-cli export P.rivage --out DIR`: pairs.csv, labels.csv, labels.json,
// changes.geojson, changes_coco.json, coarse_truth_A_B.csv per surveys labelled (for
// align-eval --truth), changes/N/{a.png,b.png,flicker.gif}, map.png and report.html, all in
// DIR written whole or not at all (an OutputFolder of "export": an earlier export is replaced,
// a folder of other files only when `replace`, --force). Returns the number of files written.
struct ExportSummary {
  int comparisons = 0, pairs = 0, labels = 0, annotations = 0, files = 0;
};
ExportSummary ExportProject(project::Project& project, const std::string& out_dir,
                            Feedback* feedback = nullptr, bool replace = false);

}  // namespace rivage::exports
