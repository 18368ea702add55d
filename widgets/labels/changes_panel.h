#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>
#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace rivage {

// One suggested change of the comparison, as listed.
struct CandidateRow {
  qint64 id = 0;
  int pair = 0;
  double score = 0;
  QString status;  // open, accepted, rejected
};

// One annotation of the comparison, as listed.
struct AnnotationRow {
  qint64 id = 0;
  int pair = 0;
  QChar image = QLatin1Char('a');
  QString category;
  int severity = 1;
  QString note;
};

// The change annotation controls beside the viewers: the comparison's suggested candidates
// (accept makes an annotation of one, reject dismisses it), the category (the eight, the
// user's own, or a new name typed in), note and severity of the next annotation, the tools
// to draw one on a viewer (rectangle, polygon), and the comparison's annotations: selecting
// one puts its category, note and severity in the fields, which "Save edits" stores into it;
// Delete removes it. Selecting a row asks the window to show its pair. Holds no data of its
// own beyond what it lists.
class ChangesPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ChangesPanel(QWidget* parent = nullptr);

  void setCandidates(const std::vector<CandidateRow>& rows);
  void setAnnotations(const std::vector<AnnotationRow>& rows);
  void setCategories(const QStringList& categories);
  // Disables everything that writes (a project opened read-only).
  void setWritable(bool writable);

  // What the next annotation gets.
  QString category() const;  // lower-case, spaces as underscores
  QString note() const;
  int severity() const;
  void setCategory(const QString& category);
  void setNote(const QString& note);
  void setSeverity(int severity);

  // The selected candidate's id, or 0.
  qint64 selectedCandidate() const;
  void selectCandidate(qint64 id);
  // The selected annotation's id, or 0.
  qint64 selectedAnnotation() const;
  void selectAnnotation(qint64 id);
  int candidateCount() const;
  int annotationCount() const;
  QString candidateText(int row) const;
  QString annotationText(int row) const;
  QPushButton* acceptButton() const { return accept_; }
  QPushButton* rejectButton() const { return reject_; }
  QPushButton* rectangleButton() const { return rectangle_; }
  QPushButton* polygonButton() const { return polygon_; }
  QPushButton* suggestButton() const { return suggest_; }
  QPushButton* editButton() const { return edit_; }
  QPushButton* deleteButton() const { return delete_; }
  void setStatus(const QString& text);
  QString status() const;

 signals:
  void candidateSelected(qint64 id, int pair);
  void acceptRequested(qint64 id);
  void rejectRequested(qint64 id);
  void suggestRequested();
  // Draw the next annotation with this tool: 1 rectangle, 2 polygon, 0 none.
  void drawRequested(int tool);
  void annotationSelected(qint64 id, int pair);
  // The selected annotation: the fields' category, note and severity into it; delete it.
  void editRequested(qint64 id);
  void deleteRequested(qint64 id);

 private:
  void UpdateButtons();

  QListWidget* candidates_;
  QListWidget* annotations_;
  QComboBox* category_;
  QLineEdit* note_;
  QSpinBox* severity_;
  QPushButton* accept_;
  QPushButton* reject_;
  QPushButton* suggest_;
  QPushButton* rectangle_;
  QPushButton* polygon_;
  QPushButton* edit_;
  QPushButton* delete_;
  QLabel* status_;
  bool writable_ = true;
};

}  // namespace rivage
