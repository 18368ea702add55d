#pragma once

#include <QObject>
#include <QString>
#include <memory>

#include "core/survey/survey_set.h"

namespace rivage {

// The surveys the workstation shows, shared by all views (read-only for them).
class SurveyModel : public QObject {
  Q_OBJECT

 public:
  explicit SurveyModel(QObject* parent = nullptr);
  ~SurveyModel() override;

  void setSurveys(SurveySet set, const QString& source);
  const SurveySet& set() const { return *set_; }
  int count() const { return static_cast<int>(set_->surveys.size()); }
  const Survey& survey(int i) const { return set_->surveys.at(i); }
  const QString& source() const { return source_; }

 signals:
  void surveysChanged();

 private:
  std::unique_ptr<SurveySet> set_;
  QString source_;
};

}  // namespace rivage
