#include "widgets/plots/plot_export.h"

#include <qcustomplot.h>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QSvgGenerator>

namespace rivage {

QString ExportPlot(QCustomPlot* plot, const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  const QString temporary = path + QStringLiteral(".part");
  const int w = std::max(plot->width(), 640), h = std::max(plot->height(), 400);
  bool ok = false;
  if (suffix == QLatin1String("png")) {
    ok = plot->savePng(temporary, w, h, 1.0, -1, 96);
  } else if (suffix == QLatin1String("pdf")) {
    ok = plot->savePdf(temporary, w, h);
  } else if (suffix == QLatin1String("svg")) {
    QSvgGenerator svg;
    svg.setFileName(temporary);
    svg.setSize(QSize(w, h));
    svg.setViewBox(QRect(0, 0, w, h));
    svg.setTitle(QStringLiteral("Rivage"));
    QCPPainter painter;
    ok = painter.begin(&svg);
    if (ok) {
      plot->toPainter(&painter, w, h);
      ok = painter.end();
    }
  } else {
    return QCustomPlot::tr("%1: unknown format '%2' (use .png, .svg or .pdf)").arg(path, suffix);
  }
  if (ok && QFile::exists(path)) QFile::remove(path);
  if (ok && QFile::rename(temporary, path)) return {};
  QFile::remove(temporary);
  return QCustomPlot::tr("Cannot write %1").arg(path);
}

void AddExportMenu(QCustomPlot* plot) {
  plot->setContextMenuPolicy(Qt::CustomContextMenu);
  QObject::connect(plot, &QWidget::customContextMenuRequested, plot, [plot](const QPoint& at) {
    QMenu menu(plot);
    menu.addAction(QCustomPlot::tr("Export as PNG, SVG or PDF…"), plot, [plot] {
      const QString path = QFileDialog::getSaveFileName(
          plot, QCustomPlot::tr("Export plot"), QStringLiteral("plot.png"),
          QCustomPlot::tr("Images (*.png *.svg *.pdf)"));
      if (path.isEmpty()) return;
      const QString error = ExportPlot(plot, path);
      if (!error.isEmpty()) QMessageBox::warning(plot, QCustomPlot::tr("Export plot"), error);
    });
    menu.exec(plot->mapToGlobal(at));
  });
}

}  // namespace rivage
