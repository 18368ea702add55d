#include "widgets/labels/labeling_session.h"

#include <QKeyEvent>
#include <QUndoStack>

#include "core/util/error.h"

namespace rivage {

LabelingSession::LabelingSession(labels::LabelJournal* journal, int64_t comparison,
                                 std::vector<LabelingPair> pairs, QString author, QObject* parent)
    : QObject(parent),
      journal_(journal),
      comparison_(comparison),
      pairs_(std::move(pairs)),
      author_(std::move(author)) {
  if (pairs_.empty()) throw Error("labelling: the comparison has no registered pair");
  Refresh();
  shown_.start();
}

LabelingSession::~LabelingSession() = default;

std::optional<labels::AlignmentQuality> LabelingSession::qualityOf(int pair) const {
  if (pair < 0 || pair >= static_cast<int>(latest_.size())) return std::nullopt;
  return latest_[pair];
}

void LabelingSession::Refresh() {
  latest_.assign(pairs_.size(), std::nullopt);
  const std::vector<labels::Label> latest = labels::LatestLabels(journal_->Labels(comparison_));
  for (const labels::Label& l : latest) {
    if (l.kind != labels::LabelKind::kQuality || l.pair < 0 || l.pair >= pairCount()) continue;
    latest_[l.pair] = labels::ParseAlignmentQuality(l.value);
  }
  counts_ = labels::CountQualities(latest, comparison_);
  emit countsChanged();
}

void LabelingSession::label(labels::AlignmentQuality quality) {
  const LabelingPair& pair = currentPair();
  labels::LabelAction action;
  action.author = author_.toStdString();
  action.after.kind = labels::LabelKind::kQuality;
  action.after.comparison = comparison_;
  action.after.pair = pair.index;
  action.after.a_survey = pair.a_survey;
  action.after.b_survey = pair.b_survey;
  action.after.a_seq = pair.a_seq;
  action.after.b_seq = pair.b_seq;
  action.after.value = labels::AlignmentQualityName(quality);
  action.after.seconds = shown_.elapsed() / 1000.0;
  action.after.author = author_.toStdString();
  action.before = action.after;
  action.before.seconds = 0;
  const auto previous = qualityOf(current_);
  action.before.value = previous ? labels::AlignmentQualityName(*previous) : labels::kLabelCleared;
  action.text = tr("Pair %1: %2").arg(pair.index).arg(action.after.value.c_str()).toStdString();
  try {
    if (pusher_) {
      if (!pusher_(action)) return;
    } else {
      action.position = journal_->LoadStack(labels::kWindowStack).index;
      journal_->PushAction(labels::kWindowStack, action);
    }
  } catch (const Error& e) {
    emit failed(QString::fromStdString(e.what()));
    return;
  }
  Refresh();
  next();
}

std::optional<labels::AlignmentQuality> LabelingSession::QualityOfKey(const QKeyEvent* event) {
  if (event->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) {
    return std::nullopt;
  }
  // The character first: it is what the person typed whatever the layout.
  const QString text = event->text().toLower();
  if (text == QLatin1String("g")) return labels::AlignmentQuality::kPrecise;
  if (text == QLatin1String("c")) return labels::AlignmentQuality::kCoarse;
  if (text == QLatin1String("b")) return labels::AlignmentQuality::kMisaligned;
  if (!text.isEmpty()) return std::nullopt;
  switch (event->key()) {
    case Qt::Key_G:
      return labels::AlignmentQuality::kPrecise;
    case Qt::Key_C:
      return labels::AlignmentQuality::kCoarse;
    case Qt::Key_B:
      return labels::AlignmentQuality::kMisaligned;
    default:
      return std::nullopt;
  }
}

bool LabelingSession::handleKey(const QKeyEvent* event) {
  if (const auto q = QualityOfKey(event)) {
    label(*q);
    return true;
  }
  if (undo_stack_ != nullptr && event->matches(QKeySequence::Undo)) {
    undo_stack_->undo();
    return true;
  }
  if (undo_stack_ != nullptr && event->matches(QKeySequence::Redo)) {
    undo_stack_->redo();
    return true;
  }
  if (event->key() == Qt::Key_Space && !(event->modifiers() & Qt::ControlModifier)) {
    emit sideBySideToggled();
    return true;
  }
  return false;
}

void LabelingSession::setCurrent(int pair) {
  pair = std::clamp(pair, 0, pairCount() - 1);
  if (pair == current_) return;
  current_ = pair;
  shown_.restart();
  emit currentChanged(current_);
}

void LabelingSession::next() { setCurrent(current_ + 1); }
void LabelingSession::previous() { setCurrent(current_ - 1); }

}  // namespace rivage
