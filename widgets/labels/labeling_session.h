#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/labels/label.h"
#include "core/labels/label_journal.h"

class QKeyEvent;
class QUndoStack;

namespace rivage {

// One registered pair as the labeller sees it.
struct LabelingPair {
  int index = 0;
  std::string a_survey, b_survey;
  seq_t a_seq = 0, b_seq = 0;
};

// The alignment-quality labelling of one comparison (paper §6.4), with no widget of its own:
// the current pair, one key per label (g precise, c coarse, b misaligned, as the authors'
// tool: the same keys on AZERTY and QWERTY; matched on the typed character), Space for
// side by side, the time spent on each pair, the next pair shown at once, live shares.
// Every label is committed before the call returns, as an action of the window's one undo
// stack (the pusher; app/gui's LabelUndo), which the panel's Undo/Redo and Ctrl+Z /
// Ctrl+Shift+Z drive. Without a pusher the label is stored in the journal's kWindowStack
// (undone by whoever rebuilds that stack).
class LabelingSession : public QObject {
  Q_OBJECT

 public:
  LabelingSession(labels::LabelJournal* journal, int64_t comparison,
                  std::vector<LabelingPair> pairs, QString author, QObject* parent = nullptr);
  ~LabelingSession() override;

  // Stores a label action (position set by the pusher); true when it was stored, false (the
  // reason already reported) when not.
  using Pusher = std::function<bool(labels::LabelAction)>;
  void setPusher(Pusher pusher) { pusher_ = std::move(pusher); }
  // The window's undo stack, for the panel's buttons and the undo keys (not owned; may be
  // null).
  void setUndoStack(QUndoStack* stack) { undo_stack_ = stack; }
  QUndoStack* undoStack() const { return undo_stack_; }
  // Reads the labels again (after an undo or redo changed them).
  void refresh() { Refresh(); }
  int64_t comparison() const { return comparison_; }
  int pairCount() const { return static_cast<int>(pairs_.size()); }
  int current() const { return current_; }
  const LabelingPair& currentPair() const { return pairs_[current_]; }
  // The latest quality label of a pair (none when unlabelled or cleared).
  std::optional<labels::AlignmentQuality> qualityOf(int pair) const;
  labels::QualityCounts counts() const { return counts_; }
  // Labels the current pair (time since it was shown), then shows the next pair.
  void label(labels::AlignmentQuality quality);
  // The labelling keys; true when the event was one (the caller then stops it).
  bool handleKey(const QKeyEvent* event);
  // The quality a key stands for, by the character typed (then the key code): g, c, b.
  static std::optional<labels::AlignmentQuality> QualityOfKey(const QKeyEvent* event);

 public slots:
  void setCurrent(int pair);
  void next();
  void previous();

 signals:
  void currentChanged(int pair);
  void countsChanged();
  void sideBySideToggled();
  // A label could not be stored (the message says why); nothing was changed.
  void failed(const QString& message);

 private:
  void Refresh();  // latest labels and counts from the journal

  labels::LabelJournal* journal_;
  int64_t comparison_;
  std::vector<LabelingPair> pairs_;
  QString author_;
  Pusher pusher_;
  QUndoStack* undo_stack_ = nullptr;
  int current_ = 0;
  QElapsedTimer shown_;
  std::vector<std::optional<labels::AlignmentQuality>> latest_;
  labels::QualityCounts counts_;
};

}  // namespace rivage
