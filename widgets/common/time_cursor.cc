#include "widgets/common/time_cursor.h"

namespace rivage {

void TimeCursor::setCurrent(int survey, int frame) {
  if (survey == survey_ && frame == frame_) return;
  survey_ = survey;
  frame_ = frame;
  emit changed(survey_, frame_);
}

void TimeCursor::setPair(qint64 comparison, int pair) {
  if (comparison == comparison_ && pair == pair_) return;
  comparison_ = comparison;
  pair_ = pair;
  emit pairChanged(comparison_, pair_);
}

}  // namespace rivage
