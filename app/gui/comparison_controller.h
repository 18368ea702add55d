#pragma once

#include <QObject>
#include <QString>
#include <map>
#include <memory>
#include <vector>

#include "core/project/records.h"
#include "widgets/plots/cost_matrix_view.h"

class QWidget;

namespace rivage {

namespace project {
class Project;
}
class CostMatrixView;
class FlickerPanel;
class ImageCache;
class ProjectTimeline;
class QualityPlot;
class SideBySideView;
class SurveyModel;
class TimeCursor;
class TrajectoryMapView;

// What the workstation shows of a project's comparisons: it reads the project (read-only,
// through core/project), and feeds the flicker and side-by-side viewers, the cost matrix, the
// timeline's comparisons and the quality plot with the current comparison and pair (the
// TimeCursor's). Images and flows are decoded ahead by the ImageCache, never on the GUI thread.
class ComparisonController : public QObject {
  Q_OBJECT

 public:
  struct Views {
    FlickerPanel* flicker = nullptr;
    SideBySideView* side = nullptr;
    CostMatrixView* matrix = nullptr;
    ProjectTimeline* timeline = nullptr;
    QualityPlot* quality = nullptr;
    TrajectoryMapView* map = nullptr;
  };
  ComparisonController(SurveyModel* model, TimeCursor* cursor, Views views,
                       QObject* parent = nullptr);
  ~ComparisonController() override;

  // The project whose surveys the model holds (same order); null to close.
  void setProject(std::shared_ptr<project::Project> project);
  project::Project* project() const { return project_.get(); }
  // Re-reads comparisons and pairs (after a comparison ran).
  void reload();

  // Shows pair `pair` of the newest comparison of survey a (reference) onto b (target).
  // Returns an empty string, or a message saying what is unknown (survey, comparison, pair).
  QString showComparison(const QString& a, const QString& b, int pair);
  // Shows pair `pair` of comparison `id`; same errors.
  QString showPair(qint64 id, int pair);
  // The current comparison, or null.
  const project::ComparisonRecord* current() const;
  int pairCount() const;
  // Shows a coarse alignment's cost matrix (matrix.csv and path.csv of `rivage-cli align --out
  // DIR`, read by the caller) instead of the current comparison's path; rows are frames of the
  // reference, columns of the target, by seq.
  void setCostMatrix(const CostMatrix& matrix, std::vector<seq_t> a_seqs, std::vector<seq_t> b_seqs,
                     const QString& a_name, const QString& b_name);
  // Time-lapse: the flicker blinks the reference frame and every registered target of it, from
  // all the comparisons of the same reference that hold a pair of that frame (by date).
  void setTimeLapse(bool on);
  bool timeLapse() const { return time_lapse_; }
  // The pair's images (and flow) are decoded and on screen in the viewers shown (a hidden
  // viewer is filled when it is shown: pairShown() is false again until it is).
  bool pairShown() const { return shown_; }
  ImageCache* cache() const { return cache_; }
  // Survey index in the model of a survey id, or -1.
  int surveyIndex(const QString& id) const;
  std::vector<project::ComparisonRecord> comparisonsOf(int a, int b) const;

 public slots:
  void next();
  void previous();

 signals:
  // The current pair is on screen (for screenshots and tests).
  void pairShownChanged(bool shown);
  // The comparison's stored cost matrix could not be read (the panel shows the path only).
  void matrixError(const QString& error);

 private:
  struct PairPaths;
  PairPaths pathsOf(const project::PairRecord& pair) const;
  // Shows the current pair anew (another pair, registered/original, time-lapse).
  void invalidate();
  // Fills the viewers on screen that do not show the current pair yet.
  void present();
  bool eventFilter(QObject* watched, QEvent* event) override;
  // Fills `viewer` (the flicker or side-by-side view) if it does not show the current pair.
  void viewerShown(QWidget* viewer);
  void prefetchAround();
  // The registered images of the current reference frame in every comparison of its survey.
  void timeLapseImages(const PairPaths& current, QStringList* paths, QStringList* labels) const;
  void refreshTimeline();
  void refreshQuality();
  void refreshMatrix();
  void showPathMatrix();
  // Marks the current pair in the matrix panel.
  void markMatrixCurrent();
  int frameOfSeq(int survey, seq_t seq) const;

  SurveyModel* model_;
  TimeCursor* cursor_;
  Views views_;
  ImageCache* cache_;
  std::shared_ptr<project::Project> project_;
  std::vector<project::ComparisonRecord> comparisons_;
  std::vector<project::PairRecord> pairs_;  // of the current comparison
  int current_ = -1;                        // index into comparisons_
  mutable std::map<int, std::map<seq_t, int>> frame_of_seq_;
  bool shown_ = false;
  // What the viewers show: serial_ counts invalidate()s, each viewer keeps the one it shows.
  int serial_ = 0;
  int flicker_serial_ = -1;
  int side_serial_ = -1;
  bool syncing_timeline_ = false;  // showPair() moving the timeline's picks itself
  bool time_lapse_ = false;
  // The matrix panel's rows and columns as frame seqs of the reference and the target.
  std::vector<seq_t> matrix_a_seqs_;
  std::vector<seq_t> matrix_b_seqs_;
  bool matrix_from_file_ = false;  // a matrix.csv the user opened stays until another is
  int matrix_generation_ = 0;      // a background read of an older comparison's is dropped
};

}  // namespace rivage
