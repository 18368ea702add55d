#include "widgets/common/time_cursor.h"

namespace rivage {

void TimeCursor::setCurrent(int survey, int frame) {
  if (survey == survey_ && frame == frame_) return;
  survey_ = survey;
  frame_ = frame;
  emit changed(survey_, frame_);
}

}  // namespace rivage
