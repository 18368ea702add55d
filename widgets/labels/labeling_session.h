#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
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
// Every label is committed through the journal before the call returns; the QUndoStack's
// commands write their undo/redo through it too, and the stack itself is persisted (reopening
// the comparison restores it, undo and redo included).
class LabelingSession : public QObject {
  Q_OBJECT

 public:
  LabelingSession(labels::LabelJournal* journal, int64_t comparison,
                  std::vector<LabelingPair> pairs, QString author, QObject* parent = nullptr);
  ~LabelingSession() override;

  QUndoStack* undoStack() const { return undo_stack_; }
  int64_t comparison() const { return comparison_; }
  int pairCount() const { return static_cast<int>(pairs_.size()); }
  int current() const { return current_; }
  const LabelingPair& currentPair() const { return pairs_[current_]; }
  // The latest quality label of a pair (none when unlabelled or cleared).
  std::optional<labels::AlignmentQuality> qualityOf(int pair) const;
  labels::QualityCounts counts() const { return counts_; }
  // The stack's name in the journal.
  std::string stackName() const;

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
  friend class QualityCommand;
  void Refresh();  // latest labels and counts from the journal

  labels::LabelJournal* journal_;
  int64_t comparison_;
  std::vector<LabelingPair> pairs_;
  QString author_;
  QUndoStack* undo_stack_;
  int current_ = 0;
  QElapsedTimer shown_;
  std::vector<std::optional<labels::AlignmentQuality>> latest_;
  labels::QualityCounts counts_;
  bool restoring_ = false;  // commands neither write nor refresh while the stack is rebuilt
};

}  // namespace rivage
