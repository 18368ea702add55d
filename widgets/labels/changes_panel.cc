#include "widgets/labels/changes_panel.h"

#include <QColor>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace rivage {
namespace {

constexpr int kIdRole = Qt::UserRole;
constexpr int kPairRole = Qt::UserRole + 1;
constexpr int kStatusRole = Qt::UserRole + 2;
constexpr int kCategoryRole = Qt::UserRole + 3;
constexpr int kSeverityRole = Qt::UserRole + 4;
constexpr int kNoteRole = Qt::UserRole + 5;

QString StatusText(const QString& status) {
  if (status == QLatin1String("accepted")) return ChangesPanel::tr("accepted");
  if (status == QLatin1String("rejected")) return ChangesPanel::tr("rejected");
  return ChangesPanel::tr("open");
}

}  // namespace

ChangesPanel::ChangesPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Suggested changes (strongest first)"), this));
  candidates_ = new QListWidget(this);
  candidates_->setObjectName(QStringLiteral("candidates"));
  layout->addWidget(candidates_, 2);
  auto* candidate_buttons = new QHBoxLayout;
  suggest_ = new QPushButton(tr("Suggest"), this);
  suggest_->setToolTip(
      tr("Find the regions that differ beyond the season (as rivage-cli changes)"));
  accept_ = new QPushButton(tr("Accept"), this);
  accept_->setToolTip(tr("Make an annotation of the selected suggestion, with the category below"));
  reject_ = new QPushButton(tr("Reject"), this);
  for (QPushButton* b : {suggest_, accept_, reject_}) candidate_buttons->addWidget(b);
  layout->addLayout(candidate_buttons);

  auto* form = new QFormLayout;
  category_ = new QComboBox(this);
  category_->setEditable(true);  // a new category is typed in
  category_->setInsertPolicy(QComboBox::NoInsert);
  note_ = new QLineEdit(this);
  severity_ = new QSpinBox(this);
  severity_->setRange(1, 3);
  severity_->setToolTip(tr("1 minor, 2 notable, 3 major"));
  form->addRow(tr("Category"), category_);
  form->addRow(tr("Note"), note_);
  form->addRow(tr("Severity"), severity_);
  layout->addLayout(form);
  auto* draw = new QHBoxLayout;
  rectangle_ = new QPushButton(tr("Draw rectangle"), this);
  polygon_ = new QPushButton(tr("Draw polygon"), this);
  polygon_->setToolTip(tr("Click each corner on a viewer; double-click or Enter closes it"));
  for (QPushButton* b : {rectangle_, polygon_}) {
    b->setCheckable(true);
    draw->addWidget(b);
  }
  layout->addLayout(draw);
  layout->addWidget(new QLabel(tr("Annotations of this comparison"), this));
  annotations_ = new QListWidget(this);
  annotations_->setObjectName(QStringLiteral("annotations"));
  layout->addWidget(annotations_, 1);
  auto* annotation_buttons = new QHBoxLayout;
  edit_ = new QPushButton(tr("Save edits"), this);
  edit_->setToolTip(tr("Give the selected annotation the category, note and severity above"));
  delete_ = new QPushButton(tr("Delete"), this);
  delete_->setToolTip(tr("Delete the selected annotation (Ctrl+Z brings it back)"));
  for (QPushButton* b : {edit_, delete_}) annotation_buttons->addWidget(b);
  layout->addLayout(annotation_buttons);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(status_);

  connect(candidates_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    UpdateButtons();
    if (item)
      emit candidateSelected(item->data(kIdRole).toLongLong(), item->data(kPairRole).toInt());
  });
  connect(annotations_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    UpdateButtons();
    if (!item) return;
    // Its details in the fields, to be edited and saved.
    setCategory(item->data(kCategoryRole).toString());
    setNote(item->data(kNoteRole).toString());
    setSeverity(item->data(kSeverityRole).toInt());
    emit annotationSelected(item->data(kIdRole).toLongLong(), item->data(kPairRole).toInt());
  });
  connect(edit_, &QPushButton::clicked, this, [this] {
    if (const qint64 id = selectedAnnotation()) emit editRequested(id);
  });
  connect(delete_, &QPushButton::clicked, this, [this] {
    if (const qint64 id = selectedAnnotation()) emit deleteRequested(id);
  });
  connect(accept_, &QPushButton::clicked, this, [this] {
    if (const qint64 id = selectedCandidate()) emit acceptRequested(id);
  });
  connect(reject_, &QPushButton::clicked, this, [this] {
    if (const qint64 id = selectedCandidate()) emit rejectRequested(id);
  });
  connect(suggest_, &QPushButton::clicked, this, &ChangesPanel::suggestRequested);
  connect(rectangle_, &QPushButton::toggled, this, [this](bool on) {
    if (on) polygon_->setChecked(false);
    emit drawRequested(on ? 1 : polygon_->isChecked() ? 2 : 0);
  });
  connect(polygon_, &QPushButton::toggled, this, [this](bool on) {
    if (on) rectangle_->setChecked(false);
    emit drawRequested(on ? 2 : rectangle_->isChecked() ? 1 : 0);
  });
  UpdateButtons();
}

void ChangesPanel::setCandidates(const std::vector<CandidateRow>& rows) {
  const qint64 selected = selectedCandidate();
  QSignalBlocker block(candidates_);
  candidates_->clear();
  for (const CandidateRow& r : rows) {
    auto* item = new QListWidgetItem(tr("#%1 · pair %2 · score %3 · %4")
                                         .arg(r.id)
                                         .arg(r.pair)
                                         .arg(r.score, 0, 'f', 1)
                                         .arg(StatusText(r.status)),
                                     candidates_);
    item->setData(kIdRole, r.id);
    item->setData(kPairRole, r.pair);
    item->setData(kStatusRole, r.status);
    if (r.status != QLatin1String("open")) item->setForeground(QColor(130, 130, 130));
    if (r.id == selected) candidates_->setCurrentItem(item);
  }
  UpdateButtons();
}

void ChangesPanel::setAnnotations(const std::vector<AnnotationRow>& rows) {
  const qint64 selected = selectedAnnotation();
  QSignalBlocker block(annotations_);
  annotations_->clear();
  for (const AnnotationRow& r : rows) {
    QString text = tr("#%1 · pair %2 image %3 · %4 · severity %5")
                       .arg(r.id)
                       .arg(r.pair)
                       .arg(r.image)
                       .arg(r.category)
                       .arg(r.severity);
    if (!r.note.isEmpty()) text += QStringLiteral(" · ") + r.note;
    auto* item = new QListWidgetItem(text, annotations_);
    item->setData(kIdRole, r.id);
    item->setData(kPairRole, r.pair);
    item->setData(kCategoryRole, r.category);
    item->setData(kSeverityRole, r.severity);
    item->setData(kNoteRole, r.note);
    if (r.id == selected) annotations_->setCurrentItem(item);
  }
  UpdateButtons();
}

void ChangesPanel::setCategories(const QStringList& categories) {
  const QString current = category_->currentText();
  category_->clear();
  category_->addItems(categories);
  if (!current.isEmpty()) category_->setCurrentText(current);
}

void ChangesPanel::setWritable(bool writable) {
  writable_ = writable;
  for (QWidget* w :
       std::initializer_list<QWidget*>{suggest_, rectangle_, polygon_, category_, note_, severity_})
    w->setEnabled(writable);
  UpdateButtons();
}

void ChangesPanel::UpdateButtons() {
  const QListWidgetItem* item = candidates_->currentItem();
  const bool open = item && item->data(kStatusRole).toString() == QLatin1String("open");
  accept_->setEnabled(writable_ && open);
  reject_->setEnabled(writable_ && open);
  const bool annotation = annotations_->currentItem() != nullptr;
  edit_->setEnabled(writable_ && annotation);
  delete_->setEnabled(writable_ && annotation);
}

QString ChangesPanel::category() const {
  return category_->currentText().trimmed().toLower().replace(QLatin1Char(' '), QLatin1Char('_'));
}
QString ChangesPanel::note() const { return note_->text(); }
int ChangesPanel::severity() const { return severity_->value(); }
void ChangesPanel::setCategory(const QString& category) { category_->setCurrentText(category); }
void ChangesPanel::setNote(const QString& note) { note_->setText(note); }
void ChangesPanel::setSeverity(int severity) { severity_->setValue(severity); }

qint64 ChangesPanel::selectedCandidate() const {
  const QListWidgetItem* item = candidates_->currentItem();
  return item ? item->data(kIdRole).toLongLong() : 0;
}

void ChangesPanel::selectCandidate(qint64 id) {
  for (int i = 0; i < candidates_->count(); ++i)
    if (candidates_->item(i)->data(kIdRole).toLongLong() == id) candidates_->setCurrentRow(i);
}

qint64 ChangesPanel::selectedAnnotation() const {
  const QListWidgetItem* item = annotations_->currentItem();
  return item ? item->data(kIdRole).toLongLong() : 0;
}

void ChangesPanel::selectAnnotation(qint64 id) {
  for (int i = 0; i < annotations_->count(); ++i)
    if (annotations_->item(i)->data(kIdRole).toLongLong() == id) annotations_->setCurrentRow(i);
}

int ChangesPanel::candidateCount() const { return candidates_->count(); }
int ChangesPanel::annotationCount() const { return annotations_->count(); }
QString ChangesPanel::candidateText(int row) const {
  return row >= 0 && row < candidates_->count() ? candidates_->item(row)->text() : QString();
}
QString ChangesPanel::annotationText(int row) const {
  return row >= 0 && row < annotations_->count() ? annotations_->item(row)->text() : QString();
}
void ChangesPanel::setStatus(const QString& text) { status_->setText(text); }
QString ChangesPanel::status() const { return status_->text(); }

}  // namespace rivage
