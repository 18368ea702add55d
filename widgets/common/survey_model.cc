#include "widgets/common/survey_model.h"

namespace rivage {

SurveyModel::SurveyModel(QObject* parent) : QObject(parent), set_(std::make_unique<SurveySet>()) {}
SurveyModel::~SurveyModel() = default;

void SurveyModel::setSurveys(SurveySet set, const QString& source,
                             std::vector<std::unique_ptr<slam::SlamMap>> slam) {
  *set_ = std::move(set);
  source_ = source;
  slam_ = std::move(slam);
  emit surveysChanged();
}

}  // namespace rivage
