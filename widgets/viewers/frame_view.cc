#include "widgets/viewers/frame_view.h"

#include <QPainter>
#include <algorithm>

#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"
#include "widgets/viewers/image_cache.h"

namespace rivage {

FrameView::FrameView(SurveyModel* model, TimeCursor* cursor, QWidget* parent)
    : QWidget(parent), model_(model), cursor_(cursor), cache_(new ImageCache(64ll << 20, this)) {
  setMinimumSize(176, 120);
  connect(cache_, &ImageCache::ready, this, [this](const QString& path) {
    if (path == path_ && image_.isNull()) load();
  });
  connect(cursor_, &TimeCursor::changed, this, &FrameView::load);
  connect(model_, &SurveyModel::surveysChanged, this, &FrameView::load);
  load();
}

void FrameView::showEvent(QShowEvent*) {
  if (stale_) load();
}

void FrameView::load() {
  // Hidden (a tab behind the flicker viewer): decode when shown, not on every cursor move.
  if (!isVisible() && testAttribute(Qt::WA_WState_Created)) {
    stale_ = true;
    return;
  }
  stale_ = false;
  image_ = QImage();
  path_.clear();
  const int s = cursor_->survey(), f = cursor_->frame();
  if (s < 0 || s >= model_->count() || f < 0 ||
      f >= static_cast<int>(model_->survey(s).frames.size())) {
    status_ = tr("No frame selected");
  } else {
    const Survey& survey = model_->survey(s);
    const Frame& frame = survey.frames[f];
    const QString path = QString::fromStdString(survey.ImagePath(frame));
    if (!frame.has_image()) {
      status_ = tr("Image missing: %1").arg(path);
    } else {
      path_ = path;
      image_ = cache_->image(path);
      if (!cache_->error(path).isEmpty())
        status_ = cache_->error(path);
      else if (image_.isNull())
        status_ = tr("Loading %1…").arg(path);  // ImageCache::ready comes back here
      else
        status_ = tr("Survey %1, image %2").arg(QString::fromStdString(survey.id)).arg(frame.seq);
      // Stepping forward finds the next frames decoded.
      QStringList ahead;
      for (int k = f + 1; k < std::min<int>(f + 3, survey.frames.size()); ++k)
        if (survey.frames[k].has_image())
          ahead << QString::fromStdString(survey.ImagePath(survey.frames[k]));
      cache_->prefetch(ahead);
    }
  }
  update();
}

void FrameView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(30, 30, 30));
  if (!image_.isNull()) {
    QSize size = image_.size().scaled(this->size(), Qt::KeepAspectRatio);
    QRect target(QPoint((width() - size.width()) / 2, (height() - size.height()) / 2), size);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.drawImage(target, image_);
  }
  painter.setPen(QColor(235, 235, 235));
  painter.drawText(rect().adjusted(6, 4, -6, -4),
                   Qt::AlignBottom | Qt::AlignLeft | Qt::TextWordWrap, status_);
}

}  // namespace rivage
