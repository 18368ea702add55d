#include "widgets/labels/labeling_panel.h"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "widgets/labels/labeling_session.h"

namespace rivage {
namespace {

QString Share(int n, int total) {
  return total > 0 ? QStringLiteral("%1 (%2 %)").arg(n).arg(100.0 * n / total, 0, 'f', 0)
                   : QString::number(n);
}

QString QualityText(labels::AlignmentQuality q) {
  switch (q) {
    case labels::AlignmentQuality::kPrecise:
      return LabelingPanel::tr("precise");
    case labels::AlignmentQuality::kCoarse:
      return LabelingPanel::tr("coarse");
    case labels::AlignmentQuality::kMisaligned:
      return LabelingPanel::tr("misaligned");
  }
  return {};
}

}  // namespace

LabelingPanel::LabelingPanel(LabelingSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setFocusPolicy(Qt::StrongFocus);
  auto* layout = new QVBoxLayout(this);
  pair_ = new QLabel(this);
  shares_ = new QLabel(this);
  error_ = new QLabel(this);
  error_->setStyleSheet(QStringLiteral("color: #b00"));
  error_->setWordWrap(true);
  layout->addWidget(pair_);
  layout->addWidget(shares_);
  auto* buttons = new QHBoxLayout;
  const struct {
    QString text;
    labels::AlignmentQuality quality;
  } kButtons[] = {{tr("Precise (G)"), labels::AlignmentQuality::kPrecise},
                  {tr("Coarse (C)"), labels::AlignmentQuality::kCoarse},
                  {tr("Misaligned (B)"), labels::AlignmentQuality::kMisaligned}};
  for (const auto& b : kButtons) {
    auto* button = new QPushButton(b.text, this);
    button->setFocusPolicy(Qt::NoFocus);
    const labels::AlignmentQuality q = b.quality;
    connect(button, &QPushButton::clicked, this, [this, q] { session_->label(q); });
    buttons->addWidget(button);
  }
  auto* undo = new QPushButton(tr("Undo"), this);
  auto* redo = new QPushButton(tr("Redo"), this);
  undo->setFocusPolicy(Qt::NoFocus);
  redo->setFocusPolicy(Qt::NoFocus);
  // The window's one stack: these undo its last action, whichever tool made it.
  if (QUndoStack* stack = session_->undoStack()) {
    connect(undo, &QPushButton::clicked, stack, &QUndoStack::undo);
    connect(redo, &QPushButton::clicked, stack, &QUndoStack::redo);
    connect(stack, &QUndoStack::canUndoChanged, undo, &QPushButton::setEnabled);
    connect(stack, &QUndoStack::canRedoChanged, redo, &QPushButton::setEnabled);
    undo->setEnabled(stack->canUndo());
    redo->setEnabled(stack->canRedo());
  } else {
    undo->hide();
    redo->hide();
  }
  buttons->addWidget(undo);
  buttons->addWidget(redo);
  layout->addLayout(buttons);
  layout->addWidget(error_);
  layout->addStretch();
  connect(session_, &LabelingSession::currentChanged, this, &LabelingPanel::Update);
  connect(session_, &LabelingSession::countsChanged, this, &LabelingPanel::Update);
  connect(session_, &LabelingSession::failed, error_, &QLabel::setText);
  Update();
}

void LabelingPanel::watch(QWidget* widget) { widget->installEventFilter(this); }

QString LabelingPanel::pairText() const { return pair_->text(); }
QString LabelingPanel::sharesText() const { return shares_->text(); }

void LabelingPanel::Update() {
  error_->clear();
  const LabelingPair& p = session_->currentPair();
  const auto q = session_->qualityOf(session_->current());
  pair_->setText(tr("Pair %1 of %2: %3 frame %4 / %5 frame %6 - %7")
                     .arg(session_->current() + 1)
                     .arg(session_->pairCount())
                     .arg(QString::fromStdString(p.a_survey))
                     .arg(p.a_seq)
                     .arg(QString::fromStdString(p.b_survey))
                     .arg(p.b_seq)
                     .arg(q ? QualityText(*q) : tr("not labelled")));
  const labels::QualityCounts c = session_->counts();
  shares_->setText(tr("Labelled %1 of %2: precise %3, coarse %4, misaligned %5")
                       .arg(c.total())
                       .arg(session_->pairCount())
                       .arg(Share(c.precise, c.total()))
                       .arg(Share(c.coarse, c.total()))
                       .arg(Share(c.misaligned, c.total())));
}

bool LabelingPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::KeyPress && session_->handleKey(static_cast<QKeyEvent*>(event))) {
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

void LabelingPanel::keyPressEvent(QKeyEvent* event) {
  if (session_->handleKey(event)) return;
  QWidget::keyPressEvent(event);
}

}  // namespace rivage
