#pragma once

#include <QColor>

namespace rivage {

// Distinct, saturated colours for surveys (legible on the map's dark background and the
// plots' white one). Survey i gets SurveyColor(i).
QColor SurveyColor(int index);

}  // namespace rivage
