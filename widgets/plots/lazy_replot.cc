#include "widgets/plots/lazy_replot.h"

#include <qcustomplot.h>
#include <QEvent>

namespace rivage {
namespace {

constexpr char kStale[] = "rivage_replot_when_shown";

// Installed once per plot: replots a plot marked stale as it is shown.
class ReplotOnShow : public QObject {
 public:
  explicit ReplotOnShow(QCustomPlot* plot) : QObject(plot) {}
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() == QEvent::Show && watched->property(kStale).toBool()) {
      watched->setProperty(kStale, false);
      static_cast<QCustomPlot*>(watched)->replot(QCustomPlot::rpQueuedReplot);
    }
    return false;
  }
};

}  // namespace

void ReplotWhenShown(QCustomPlot* plot) {
  if (plot->isVisible()) {
    plot->replot(QCustomPlot::rpQueuedReplot);
    return;
  }
  if (!plot->property(kStale).isValid()) plot->installEventFilter(new ReplotOnShow(plot));
  plot->setProperty(kStale, true);
}

}  // namespace rivage
