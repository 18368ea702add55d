#pragma once

#include <QObject>
#include <QString>
#include <memory>

#include <vector>

#include "core/slam/slam_result_reader.h"
#include "core/survey/survey_set.h"

namespace rivage {

// The surveys the workstation shows, shared by all views (read-only for them).
class SurveyModel : public QObject {
  Q_OBJECT

 public:
  explicit SurveyModel(QObject* parent = nullptr);
  ~SurveyModel() override;

  // `slam` holds each survey's SLAM results (null where it has none); may be empty.
  void setSurveys(SurveySet set, const QString& source,
                  std::vector<std::unique_ptr<slam::SlamMap>> slam = {});
  const SurveySet& set() const { return *set_; }
  int count() const { return static_cast<int>(set_->surveys.size()); }
  const Survey& survey(int i) const { return set_->surveys.at(i); }
  const QString& source() const { return source_; }
  // The survey's optimised trajectory and shore map, or null.
  const slam::SlamMap* slam(int i) const {
    return i >= 0 && i < static_cast<int>(slam_.size()) ? slam_[i].get() : nullptr;
  }

 signals:
  void surveysChanged();

 private:
  std::unique_ptr<SurveySet> set_;
  QString source_;
  std::vector<std::unique_ptr<slam::SlamMap>> slam_;
};

}  // namespace rivage
