#include "widgets/viewers/view_link.h"

namespace rivage {

void ViewLink::add(ImageCanvas* canvas) {
  canvases_.emplace_back(canvas);
  connect(canvas, &ImageCanvas::viewChanged, this,
          [this, canvas](const ViewState& view) { follow(canvas, view); });
}

void ViewLink::setMode(LockMode mode) {
  if (mode == mode_) return;
  mode_ = mode;
  emit modeChanged(mode_);
}

void ViewLink::follow(ImageCanvas* source, const ViewState& view) {
  if (mode_ == LockMode::kNone) return;
  for (const QPointer<ImageCanvas>& c : canvases_) {
    if (c.isNull() || c == source) continue;
    ViewState v = c->view();
    v.zoom = view.zoom;
    if (mode_ == LockMode::kZoomPan) v.center = view.center;
    c->setView(v);
  }
}

}  // namespace rivage
