// The labelling flow driven by key events, as a person types them (QWERTY and AZERTY).
#include <QKeyEvent>
#include <QTest>

#include <gtest/gtest.h>

#include "core/labels/label_journal.h"
#include "tests/support/labeling_pairs.h"
#include "tests/support/qt_app.h"
#include "widgets/labels/labeling_panel.h"
#include "widgets/labels/labeling_session.h"

namespace rivage {
namespace {

// A key event as an AZERTY keyboard sends it: the key code is the one of the physical key's
// position on a QWERTY board (what some X servers report), the text is the typed character.
void TypeAzerty(QWidget* w, Qt::Key qwerty_position, const QString& text) {
  QKeyEvent press(QEvent::KeyPress, qwerty_position, Qt::NoModifier, text);
  QKeyEvent release(QEvent::KeyRelease, qwerty_position, Qt::NoModifier, text);
  QApplication::sendEvent(w, &press);
  QApplication::sendEvent(w, &release);
}

TEST(Labeling, KeysLabelAndAdvanceWithLiveShares) {
  testing::App();
  labels::MemoryLabelJournal journal;
  LabelingSession session(&journal, 7, testing::LabelingPairs(4), "tester");
  LabelingPanel panel(&session);
  panel.show();
  QTest::keyClick(&panel, Qt::Key_G);
  EXPECT_EQ(session.current(), 1);  // the next pair at once
  QTest::keyClick(&panel, Qt::Key_C);
  QTest::keyClick(&panel, Qt::Key_B);
  EXPECT_EQ(testing::LatestLabelValues(&journal, 4),
            (std::vector<std::string>{"precise", "coarse", "misaligned", "-"}));
  EXPECT_EQ(session.counts().total(), 3);
  EXPECT_TRUE(panel.sharesText().contains("precise 1 (33 %)")) << panel.sharesText().toStdString();
  const auto labels = journal.Labels(7);
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_EQ(labels[1].a_seq, 101);
  EXPECT_EQ(labels[1].author, "tester");
  EXPECT_GE(labels[1].seconds, 0.0);
}

TEST(Labeling, AzertyCharactersLabelToo) {
  testing::App();
  labels::MemoryLabelJournal journal;
  LabelingSession session(&journal, 7, testing::LabelingPairs(3), "tester");
  LabelingPanel panel(&session);
  // On AZERTY the letters g, c, b sit where QWERTY has them, but the reported code may be
  // anything: the character decides. "q" (AZERTY's A position) labels nothing.
  TypeAzerty(&panel, Qt::Key_A, "q");
  EXPECT_EQ(session.counts().total(), 0);
  TypeAzerty(&panel, Qt::Key_unknown, "g");
  TypeAzerty(&panel, Qt::Key_unknown, "C");  // caps lock
  TypeAzerty(&panel, Qt::Key_unknown, "b");
  EXPECT_EQ(testing::LatestLabelValues(&journal, 3),
            (std::vector<std::string>{"precise", "coarse", "misaligned"}));
  int toggles = 0;
  QObject::connect(&session, &LabelingSession::sideBySideToggled, [&] { ++toggles; });
  TypeAzerty(&panel, Qt::Key_Space, " ");
  EXPECT_EQ(toggles, 1);
}

// Without the window's undo stack, each label is an action of the journal's kWindowStack
// (undone by the window: tests/app/label_undo_test.cc).
TEST(Labeling, WithoutAPusherLabelsAreActionsOfTheWindowsStack) {
  testing::App();
  labels::MemoryLabelJournal journal;
  LabelingSession session(&journal, 7, testing::LabelingPairs(3), "tester");
  session.label(labels::AlignmentQuality::kPrecise);
  session.label(labels::AlignmentQuality::kCoarse);
  const auto stack = journal.LoadStack(labels::kWindowStack);
  ASSERT_EQ(stack.actions.size(), 2u);
  EXPECT_EQ(stack.actions[1].position, 1);
  EXPECT_EQ(stack.actions[1].before.value, labels::kLabelCleared);
  EXPECT_EQ(stack.actions[1].after.value, "coarse");
  EXPECT_EQ(stack.actions[1].author, "tester");
  EXPECT_EQ(session.undoStack(), nullptr);
}

TEST(Labeling, AViewerWatchedByThePanelLabelsBeforeItsOwnKeys) {
  testing::App();
  labels::MemoryLabelJournal journal;
  LabelingSession session(&journal, 7, testing::LabelingPairs(2), "tester");
  LabelingPanel panel(&session);
  QWidget viewer;
  panel.watch(&viewer);
  QTest::keyClick(&viewer, Qt::Key_B);
  EXPECT_EQ(testing::LatestLabelValues(&journal, 2), (std::vector<std::string>{"misaligned", "-"}));
}

}  // namespace
}  // namespace rivage
