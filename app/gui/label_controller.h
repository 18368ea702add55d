#pragma once

#include <QObject>
#include <QPolygonF>
#include <QSize>
#include <QString>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/labels/label.h"
#include "core/labels/label_journal.h"

class QLabel;
class QTabWidget;
class QVBoxLayout;
class QWidget;

namespace rivage {

namespace project {
class Project;
}
namespace exports {
class ComparisonScene;
}
namespace labels {
class LabelStore;
}
class ChangesPanel;
class CoarseTruthPanel;
class CorrespondencePanel;
class StudyPlot;
class ComparisonController;
class FlickerPanel;
class LabelingPanel;
class LabelingSession;
class LabelUndo;
class TaskManager;
class ShapeTool;
class SideBySideView;
class TimeCursor;
class TrajectoryMapView;

// The labelling and change-annotation tools of the window (issue 12), on the project's one
// writer: the quality labels of the pair shown (g / c / b typed in any viewer, committed at
// once, the next pair shown, live shares, undo/redo persisted), the suggested change
// candidates (accept into an annotation, reject), annotations drawn on the viewers
// (rectangle or polygon) with their category, note and severity, and every annotation of the
// project drawn on the viewers of each pair that sees its place and on the map. Every action
// is one command of the window's one persisted undo stack (LabelUndo; Ctrl+Z / Ctrl+Shift+Z
// in any viewer or in the dock undo and redo the last one, whatever its tool). Everything is
// stored through core/labels, core/changes and core/export as the CLI stores it. Suggest runs
// as a task of the window's TaskManager (the status bar's progress and Cancel). When another
// process holds the project for writing, the window opens it read-only and a banner says so;
// the tools are then disabled.
class LabelController : public QObject {
  Q_OBJECT

 public:
  struct Views {
    FlickerPanel* flicker = nullptr;
    SideBySideView* side = nullptr;
    TrajectoryMapView* map = nullptr;
    TaskManager* tasks = nullptr;  // runs Suggest
  };
  LabelController(TimeCursor* cursor, ComparisonController* comparisons, Views views,
                  QObject* parent = nullptr);
  ~LabelController() override;

  // The dock's contents.
  QWidget* widget() const { return root_; }
  // The project's writer (opened kReadWriteOrReadOnly), or null for survey folders.
  void setProject(std::shared_ptr<project::Project> writer);
  project::Project* project() const { return writer_.get(); }
  const std::shared_ptr<project::Project>& sharedProject() const { return writer_; }
  bool writable() const;
  // What the banner says (empty when the project is writable).
  QString banner() const;

  LabelingSession* session() const { return session_; }
  // The window's one undo stack of labelling actions.
  LabelUndo* undo() const { return undo_; }
  // The engine id of the Suggest task running, or 0.
  qint64 suggestTask() const { return suggest_task_; }
  LabelingPanel* qualityPanel() const { return quality_panel_; }
  ChangesPanel* changes() const { return changes_; }
  CoarseTruthPanel* coarseTruth() const { return coarse_; }
  CorrespondencePanel* correspondences() const { return points_; }
  StudyPlot* study() const { return study_; }
  // Shows a tab of the panel: quality, changes, coarse, points or study; false if unknown.
  bool showTab(const QString& name);
  // The drawing tools of the flicker viewer (image a) and of the side-by-side images.
  ShapeTool* flickerTool() const { return flicker_tool_; }
  ShapeTool* sideATool() const { return side_a_tool_; }
  ShapeTool* sideBTool() const { return side_b_tool_; }
  // Stores an annotation of the pair shown: `image` 'a' or 'b', the polygon in pixels of an
  // image of `image_size`, with the panel's category, note and severity. Returns its id, or 0
  // with the reason in the panel's status.
  qint64 annotate(char image, const QPolygonF& polygon, QSize image_size);
  // The selected annotation given the panel's category, note and severity; deleted. Both
  // undoable. False with the reason in the panel's status.
  bool editAnnotation(qint64 id);
  bool deleteAnnotation(qint64 id);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void OpenComparison(qint64 id);
  void CloseSession();
  void RefreshChanges();
  void RefreshOverlays();
  void Accept(qint64 candidate);
  void Reject(qint64 candidate);
  void Suggest();
  void SuggestFinished(bool ok, bool cancelled, const QString& error);
  // After an action was stored, undone or redone: everything it shows, refreshed.
  void Applied(const labels::LabelAction& action, bool replayed, bool undone);
  // Pushes an action onto the undo stack; the reason in the status when refused.
  bool Push(labels::LabelAction action, labels::LabelAction* stored = nullptr);
  void RefreshCategories();
  // The live annotation `id`, or nullopt with the reason in the status.
  std::optional<changes::Annotation> Existing(qint64 id);
  QString Author() const;
  void SetTool(int tool);
  // The tab shown needs the comparison's surveys and images: loaded when it is shown.
  void LoadTab();
  void StoreCoarseTruth(int reference_frame, int target_frame, int start_frame, double seconds);
  void StoreCorrespondence(const std::vector<labels::PointMatch>& points, bool failed, QSize a_size,
                           QSize b_size, double seconds);
  // Stores a label of the panel's (author set here) as an undoable action described by
  // `text`, the reason in the status when refused.
  void StoreLabel(labels::Label label, const QString& text);
  void RefreshStudy();
  // The comparison's surveys for placing annotations (loaded once per comparison), or null
  // with the reason in the status line when they cannot be read.
  const exports::ComparisonScene* Scene();
  void Report(const QString& message);

  TimeCursor* cursor_;
  ComparisonController* comparisons_;
  Views views_;
  std::shared_ptr<project::Project> writer_;
  std::unique_ptr<labels::LabelStore> store_;
  LabelUndo* undo_;
  qint64 comparison_ = 0;
  std::unique_ptr<exports::ComparisonScene> scene_;
  qint64 scene_comparison_ = 0;
  QWidget* root_;
  QLabel* banner_;
  QTabWidget* tabs_;
  QWidget* quality_box_;
  QVBoxLayout* quality_layout_;
  QLabel* quality_hint_;
  LabelingSession* session_ = nullptr;
  LabelingPanel* quality_panel_ = nullptr;
  ChangesPanel* changes_;
  CoarseTruthPanel* coarse_;
  CorrespondencePanel* points_;
  StudyPlot* study_;
  qint64 coarse_comparison_ = 0;
  std::pair<qint64, int> points_pair_{0, -1};
  ShapeTool* flicker_tool_;
  ShapeTool* side_a_tool_;
  ShapeTool* side_b_tool_;
  qint64 suggest_task_ = 0;
  friend class SuggestTask;
};

}  // namespace rivage
