// The window's one undo stack of labelling actions (app/gui/label_undo.h) with a labelling
// session, on a journal in memory: undo and redo in the journal, the stack rebuilt as saved.
#include "app/gui/label_undo.h"

#include <gtest/gtest.h>

#include <QUndoStack>

#include "core/labels/label_journal.h"
#include "tests/support/labeling_pairs.h"
#include "widgets/labels/labeling_session.h"

namespace rivage {
namespace {

using labels::AlignmentQuality;
using labels::LabelAction;

// The session's labels go through the stack, as the window wires them.
void Wire(LabelingSession* session, LabelUndo* undo) {
  session->setUndoStack(undo->stack());
  session->setPusher([undo](LabelAction a) { return undo->push(std::move(a)).has_value(); });
  QObject::connect(undo, &LabelUndo::applied, session,
                   [session](const LabelAction& a, bool replayed, bool) {
                     session->refresh();
                     if (replayed) session->setCurrent(a.after.pair);
                   });
}

TEST(LabelUndo, RoundTripAndTheStackSurvivesAReopen) {
  labels::MemoryLabelJournal journal;
  {
    LabelUndo undo;
    undo.setJournal(&journal, "tester");
    LabelingSession session(&journal, 7, testing::LabelingPairs(3), "tester");
    Wire(&session, &undo);
    session.label(AlignmentQuality::kPrecise);  // pair 0
    session.label(AlignmentQuality::kCoarse);   // pair 1
    session.setCurrent(0);
    session.label(AlignmentQuality::kMisaligned);  // pair 0 again
    EXPECT_EQ(testing::LatestLabelValues(&journal, 3),
              (std::vector<std::string>{"misaligned", "coarse", "-"}));
    undo.stack()->undo();  // pair 0 precise again, and shown
    EXPECT_EQ(session.current(), 0);
    EXPECT_EQ(testing::LatestLabelValues(&journal, 3),
              (std::vector<std::string>{"precise", "coarse", "-"}));
    undo.stack()->undo();  // pair 1 unlabelled
    EXPECT_EQ(testing::LatestLabelValues(&journal, 3),
              (std::vector<std::string>{"precise", "-", "-"}));
    undo.stack()->redo();
    EXPECT_EQ(testing::LatestLabelValues(&journal, 3),
              (std::vector<std::string>{"precise", "coarse", "-"}));
    EXPECT_EQ(undo.stack()->index(), 2);
  }
  // History is append-only: 3 labels, 2 undos, 1 redo; the undos are the undoer's.
  const auto history = journal.Labels(7);
  EXPECT_EQ(history.size(), 6u);
  // Reopened: the same stack, nothing written by the rebuild; redo still possible.
  LabelUndo undo;
  undo.setJournal(&journal, "other");
  LabelingSession again(&journal, 7, testing::LabelingPairs(3), "other");
  Wire(&again, &undo);
  EXPECT_EQ(journal.Labels(7).size(), 6u);
  EXPECT_EQ(undo.stack()->count(), 3);
  EXPECT_EQ(undo.stack()->index(), 2);
  ASSERT_TRUE(undo.stack()->canRedo());
  undo.stack()->redo();
  EXPECT_EQ(testing::LatestLabelValues(&journal, 3),
            (std::vector<std::string>{"misaligned", "coarse", "-"}));
  EXPECT_EQ(journal.Labels(7).back().author, "other");
  undo.stack()->undo();
  undo.stack()->undo();
  undo.stack()->undo();
  EXPECT_EQ(testing::LatestLabelValues(&journal, 3), (std::vector<std::string>{"-", "-", "-"}));
  EXPECT_EQ(again.counts().total(), 0);
  // A new label after undoing drops the redo tail, in the journal too.
  again.label(AlignmentQuality::kCoarse);
  EXPECT_EQ(undo.stack()->count(), 1);
  EXPECT_EQ(journal.LoadStack(labels::kWindowStack).actions.size(), 1u);
}

TEST(LabelUndo, ARefusedActionNeverEntersTheStack) {
  labels::MemoryLabelJournal journal;
  LabelUndo undo;
  QString error;
  LabelAction nothing_to_store;
  nothing_to_store.after.value = "splendid";  // not a quality
  EXPECT_FALSE(undo.push(nothing_to_store, &error));
  EXPECT_EQ(error, "Open a project file for writing first");
  undo.setJournal(&journal, "tester");
  nothing_to_store.after.kind = labels::LabelKind::kQuality;
  nothing_to_store.after.comparison = 7;
  nothing_to_store.after.pair = 0;
  EXPECT_FALSE(undo.push(nothing_to_store, &error));
  EXPECT_TRUE(error.contains("splendid")) << error.toStdString();
  EXPECT_EQ(undo.stack()->count(), 0);
  EXPECT_TRUE(journal.LoadStack(labels::kWindowStack).actions.empty());
}

}  // namespace
}  // namespace rivage
