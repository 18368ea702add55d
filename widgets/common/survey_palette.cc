#include "widgets/common/survey_palette.h"

namespace rivage {

QColor SurveyColor(int index) {
  static const QColor kColors[] = {
      QColor(255, 160, 0),   QColor(0, 200, 255),  QColor(255, 60, 120), QColor(120, 230, 60),
      QColor(200, 110, 255), QColor(255, 230, 40), QColor(0, 230, 170),  QColor(255, 110, 60),
  };
  constexpr int n = sizeof(kColors) / sizeof(kColors[0]);
  return kColors[((index % n) + n) % n];
}

}  // namespace rivage
