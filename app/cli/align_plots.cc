#include "app/cli/align_plots.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QSvgGenerator>
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "core/util/error.h"
#include "core/util/file.h"

namespace rivage::cli {
namespace {

constexpr int kWidth = 900, kHeight = 500;

// QCustomPlot needs a QApplication (rivage-cli-align-eval's main makes one); a caller
// without one gets one on the offscreen platform, kept to the end of the process.
void EnsureApplication() {
  if (QCoreApplication::instance()) return;
  setenv("QT_QPA_PLATFORM", "offscreen", 0);
  static int argc = 1;
  static char name[] = "rivage-align-plots";
  static char* argv[] = {name, nullptr};
  new QApplication(argc, argv);  // never deleted: Qt must outlive every static destructor
}

QColor MethodColour(size_t k) {
  static const QColor colours[] = {QColor(31, 119, 180), QColor(255, 127, 14),  QColor(44, 160, 44),
                                   QColor(214, 39, 40),  QColor(148, 103, 189), QColor(140, 86, 75),
                                   QColor(227, 119, 194)};
  return colours[k % (sizeof(colours) / sizeof(colours[0]))];
}

// PNG and SVG, each under a temporary name then renamed (written whole or not at all).
void Save(QCustomPlot* plot, const std::string& dir, const std::string& name) {
  const std::string png = JoinPath(dir, name + ".png"), svg = JoinPath(dir, name + ".svg");
  const std::string png_tmp = JoinPath(dir, "." + name + ".partial.png");
  const std::string svg_tmp = JoinPath(dir, "." + name + ".partial.svg");
  if (!plot->savePng(QString::fromStdString(png_tmp), kWidth, kHeight))
    throw Error(png + ": cannot write the plot");
  {
    QSvgGenerator generator;
    generator.setFileName(QString::fromStdString(svg_tmp));
    generator.setSize(QSize(kWidth, kHeight));
    generator.setViewBox(QRect(0, 0, kWidth, kHeight));
    generator.setTitle(QString::fromStdString(name));
    QCPPainter painter(&generator);
    plot->toPainter(&painter, kWidth, kHeight);
  }
  if (std::rename(png_tmp.c_str(), png.c_str()) != 0 ||
      std::rename(svg_tmp.c_str(), svg.c_str()) != 0)
    throw Error(dir + ": cannot write the plots");
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t k = static_cast<size_t>(pos);
  const double f = pos - k;
  return k + 1 < v.size() ? v[k] * (1 - f) + v[k + 1] * f : v[k];
}

void Title(QCustomPlot* plot, const std::string& title) {
  plot->plotLayout()->insertRow(0);
  plot->plotLayout()->addElement(
      0, 0, new QCPTextElement(plot, QString::fromStdString(title), QFont("sans", 11)));
}

}  // namespace

void WriteOffsetPlots(const std::string& dir, const std::vector<OffsetSeries>& series,
                      const std::string& title) {
  EnsureApplication();
  {
    QCustomPlot plot;
    Title(&plot, title + ": offset along the survey");
    plot.legend->setVisible(true);
    double max_t = 1;
    for (size_t k = 0; k < series.size(); ++k) {
      QCPGraph* g = plot.addGraph();
      g->setName(QString::fromStdString(series[k].method));
      g->setLineStyle(QCPGraph::lsNone);
      g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, MethodColour(k), 4));
      QVector<double> x(series[k].a_t.begin(), series[k].a_t.end());
      QVector<double> y(series[k].offset_s.begin(), series[k].offset_s.end());
      g->setData(x, y);
      if (!x.isEmpty()) max_t = std::max(max_t, *std::max_element(x.begin(), x.end()));
    }
    plot.xAxis->setLabel("time along survey A (s)");
    plot.yAxis->setLabel("offset from the reference (s)");
    plot.xAxis->setRange(0, max_t);
    plot.yAxis->setRange(-30, 30);
    Save(&plot, dir, "offsets");
  }
  {
    QCustomPlot plot;
    Title(&plot, title + ": distribution of |offset|");
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    QCPStatisticalBox* box = new QCPStatisticalBox(plot.xAxis, plot.yAxis);
    QCPGraph* means = plot.addGraph();
    means->setLineStyle(QCPGraph::lsNone);
    means->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDiamond, Qt::black, Qt::white, 8));
    box->setMedianPen(QPen(Qt::red, 2));
    double top = 5;
    for (size_t k = 0; k < series.size(); ++k) {
      std::vector<double> abs;
      for (double o : series[k].offset_s) abs.push_back(std::fabs(o));
      ticker->addTick(k + 1, QString::fromStdString(series[k].method));
      if (abs.empty()) continue;
      double mean = 0;
      for (double v : abs) mean += v;
      mean /= abs.size();
      box->addData(k + 1, Percentile(abs, 0.05), Percentile(abs, 0.25), Percentile(abs, 0.5),
                   Percentile(abs, 0.75), Percentile(abs, 0.95));
      means->addData(k + 1, mean);
      top = std::max(top, Percentile(abs, 0.95) * 1.1);
    }
    plot.xAxis->setTicker(ticker);
    plot.xAxis->setRange(0.3, series.size() + 0.7);
    plot.yAxis->setRange(0, top);
    plot.yAxis->setLabel("|offset| from the reference (s)");
    Save(&plot, dir, "distribution");
  }
}

void WriteWeeksPlot(const std::string& dir, const std::vector<WeeksSeries>& series,
                    const std::string& title) {
  EnsureApplication();
  QCustomPlot plot;
  Title(&plot, title);
  plot.legend->setVisible(true);
  double max_w = 1, max_v = 5;
  for (size_t k = 0; k < series.size(); ++k) {
    QCPGraph* g = plot.addGraph();
    g->setName(QString::fromStdString(series[k].method));
    g->setPen(QPen(MethodColour(k), 2));
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, MethodColour(k), 6));
    QVector<double> x(series[k].weeks.begin(), series[k].weeks.end());
    QVector<double> y(series[k].values.begin(), series[k].values.end());
    g->setData(x, y);
    for (double w : x) max_w = std::max(max_w, w);
    for (double v : y) max_v = std::max(max_v, v * 1.1);
  }
  plot.xAxis->setLabel("weeks between the surveys");
  plot.yAxis->setLabel("median |offset| (s)");
  plot.xAxis->setRange(0, max_w + 1);
  plot.yAxis->setRange(0, max_v);
  Save(&plot, dir, "weeks");
}

}  // namespace rivage::cli
