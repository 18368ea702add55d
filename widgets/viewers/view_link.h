#pragma once

#include <QObject>
#include <QPointer>
#include <vector>

#include "widgets/viewers/image_canvas.h"

namespace rivage {

// How linked views follow each other, as DS9's blink lock: not at all, zoom only, or zoom
// and pan.
enum class LockMode { kNone = 0, kZoom = 1, kZoomPan = 2 };

// Links the zoom/pan of several ImageCanvas: when the user moves one, the others follow
// according to the lock mode. One link per window, so the flicker and side-by-side viewers
// share one lock setting.
class ViewLink : public QObject {
  Q_OBJECT

 public:
  explicit ViewLink(QObject* parent = nullptr) : QObject(parent) {}

  void add(ImageCanvas* canvas);
  LockMode mode() const { return mode_; }

 public slots:
  void setMode(LockMode mode);

 signals:
  void modeChanged(LockMode mode);

 private:
  void follow(ImageCanvas* source, const ViewState& view);

  std::vector<QPointer<ImageCanvas>> canvases_;
  LockMode mode_ = LockMode::kZoomPan;
};

}  // namespace rivage
