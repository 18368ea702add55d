#include "widgets/timeline/project_timeline.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "widgets/common/survey_palette.h"

namespace rivage {
namespace {

constexpr double kMargin = 36.0;
constexpr double kAxisFromBottom = 42.0;

}  // namespace

ProjectTimeline::ProjectTimeline(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumHeight(110);
  setToolTip(
      tr("Click: reference survey · Shift+click or right-click: target · "
         "Left/Right then R or T with the keyboard"));
}

void ProjectTimeline::setSurveys(const std::vector<TimelineSurvey>& surveys) {
  surveys_ = surveys;
  qint64 lo = 0, hi = 0;
  bool any = false;
  for (const TimelineSurvey& s : surveys_) {
    if (!s.date.isValid()) continue;
    const qint64 d = s.date.toJulianDay();
    lo = any ? std::min(lo, d) : d;
    hi = any ? std::max(hi, d) : d;
    any = true;
  }
  first_day_ = lo - 7;
  last_day_ = std::max(hi, lo) + 7;
  const int n = static_cast<int>(surveys_.size());
  if (reference_ >= n) reference_ = -1;
  if (target_ >= n) target_ = -1;
  focused_ = std::clamp(focused_, 0, std::max(0, n - 1));
  update();
}

void ProjectTimeline::setComparisons(const std::vector<TimelineComparison>& comparisons) {
  comparisons_ = comparisons;
  update();
}

void ProjectTimeline::setReference(int survey) {
  if (survey < -1 || survey >= static_cast<int>(surveys_.size()) || survey == reference_) return;
  reference_ = survey;
  if (survey >= 0) focused_ = survey;
  update();
  emit referenceChanged(reference_);
}

void ProjectTimeline::setTarget(int survey) {
  if (survey < -1 || survey >= static_cast<int>(surveys_.size()) || survey == target_) return;
  target_ = survey;
  if (survey >= 0) focused_ = survey;
  update();
  emit targetChanged(target_);
}

qint64 ProjectTimeline::dayOf(int i) const {
  const TimelineSurvey& s = surveys_[i];
  // Undated surveys are lined up after the last date, a week apart.
  return s.date.isValid() ? s.date.toJulianDay() : last_day_ + 7 * (i + 1);
}

double ProjectTimeline::xOfDay(qint64 day) const {
  qint64 end = last_day_;
  for (int i = 0; i < static_cast<int>(surveys_.size()); ++i) end = std::max(end, dayOf(i) + 7);
  const double span = std::max<qint64>(1, end - first_day_);
  return kMargin + (width() - 2 * kMargin) * (day - first_day_) / span;
}

QPointF ProjectTimeline::surveyPoint(int i) const {
  return QPointF(xOfDay(dayOf(i)), height() - kAxisFromBottom);
}

int ProjectTimeline::surveyAt(QPointF point) const {
  int best = -1;
  double best_d = 12.0;
  for (int i = 0; i < static_cast<int>(surveys_.size()); ++i) {
    const QPointF p = surveyPoint(i);
    const double d = std::abs(p.x() - point.x()) + 0.3 * std::abs(p.y() - point.y());
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

void ProjectTimeline::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), palette().base());
  const double axis_y = height() - kAxisFromBottom;
  painter.setPen(QPen(palette().text().color(), 1));
  painter.drawLine(QPointF(kMargin / 2, axis_y), QPointF(width() - kMargin / 2, axis_y));
  if (surveys_.empty()) {
    painter.drawText(rect(), Qt::AlignCenter, tr("No survey in the project"));
    return;
  }
  // Month ticks.
  const QDate first = QDate::fromJulianDay(first_day_);
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter.setFont(small);
  for (QDate m(first.year(), first.month(), 1); m.toJulianDay() <= last_day_; m = m.addMonths(1)) {
    if (m.toJulianDay() < first_day_) continue;
    const double x = xOfDay(m.toJulianDay());
    painter.setPen(QPen(palette().mid().color(), 1));
    painter.drawLine(QPointF(x, axis_y), QPointF(x, axis_y + 5));
    painter.setPen(palette().text().color());
    painter.drawText(QPointF(x + 2, axis_y + 30), QLocale().toString(m, QStringLiteral("MMM yy")));
  }
  // Gaps between consecutive dated surveys, in weeks.
  for (size_t i = 1; i < surveys_.size(); ++i) {
    if (!surveys_[i].date.isValid() || !surveys_[i - 1].date.isValid()) continue;
    const double weeks = surveys_[i - 1].date.daysTo(surveys_[i].date) / 7.0;
    const double x =
        (surveyPoint(static_cast<int>(i)).x() + surveyPoint(static_cast<int>(i) - 1).x()) / 2;
    painter.setPen(palette().mid().color());
    painter.drawText(QRectF(x - 30, axis_y + 4, 60, 14), Qt::AlignCenter,
                     tr("%1 w").arg(weeks, 0, 'f', weeks < 10 ? 1 : 0));
  }
  // Comparisons: an arc from reference to target, its quality mix at the top.
  for (const TimelineComparison& c : comparisons_) {
    if (c.a < 0 || c.b < 0 || c.a >= static_cast<int>(surveys_.size()) ||
        c.b >= static_cast<int>(surveys_.size()))
      continue;
    const QPointF pa = surveyPoint(c.a), pb = surveyPoint(c.b);
    const double lift = std::min(axis_y - 22, 18 + 0.35 * std::abs(pb.x() - pa.x()));
    QPainterPath arc(pa);
    const QPointF top((pa.x() + pb.x()) / 2, axis_y - lift);
    arc.quadTo(QPointF(top.x(), top.y() - lift * 0.3), pb);
    const bool picked = (c.a == reference_ && c.b == target_);
    painter.setPen(QPen(picked ? QColor(255, 200, 0) : palette().mid().color(), picked ? 2.5 : 1.2,
                        c.running ? Qt::DashLine : Qt::SolidLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawPath(arc);
    const int total = c.precise + c.coarse + c.misaligned;
    const QRectF bar(top.x() - 22, top.y() - 5, 44, 8);
    if (total > 0) {
      double x = bar.left();
      const std::pair<int, QColor> parts[3] = {{c.precise, QColor(40, 170, 80)},
                                               {c.coarse, QColor(240, 170, 30)},
                                               {c.misaligned, QColor(210, 50, 50)}};
      for (const auto& [n, color] : parts) {
        const double w = bar.width() * n / total;
        painter.fillRect(QRectF(x, bar.top(), w, bar.height()), color);
        x += w;
      }
    }
    painter.setPen(QPen(palette().text().color(), 0.8));
    painter.drawRect(bar);
  }
  // Surveys.
  painter.setFont(font());
  for (int i = 0; i < static_cast<int>(surveys_.size()); ++i) {
    const QPointF p = surveyPoint(i);
    const bool ref = i == reference_, tgt = i == target_;
    painter.setPen(QPen(i == focused_ && hasFocus() ? palette().highlight().color() : Qt::black,
                        i == focused_ && hasFocus() ? 2.5 : 1));
    painter.setBrush(SurveyColor(i));
    painter.drawEllipse(p, ref || tgt ? 8.0 : 5.5, ref || tgt ? 8.0 : 5.5);
    if (ref || tgt) {
      painter.setPen(Qt::black);
      painter.drawText(QRectF(p.x() - 8, p.y() - 8, 16, 16), Qt::AlignCenter,
                       ref ? tr("R", "reference survey") : tr("T", "target survey"));
    }
    painter.setPen(palette().text().color());
    painter.save();
    painter.translate(p.x() + 4, p.y() - 11);
    painter.rotate(-35);
    painter.setFont(small);
    painter.drawText(QPointF(0, 0), surveys_[i].id);
    painter.restore();
  }
}

void ProjectTimeline::mousePressEvent(QMouseEvent* event) {
  const int i = surveyAt(event->position());
  if (i < 0) return QWidget::mousePressEvent(event);
  focused_ = i;
  if (event->button() == Qt::RightButton || (event->modifiers() & Qt::ShiftModifier))
    setTarget(i);
  else if (event->button() == Qt::LeftButton)
    setReference(i);
  update();
}

void ProjectTimeline::keyPressEvent(QKeyEvent* event) {
  const int n = static_cast<int>(surveys_.size());
  switch (event->key()) {
    case Qt::Key_Left:
      focused_ = std::max(0, focused_ - 1);
      break;
    case Qt::Key_Right:
      focused_ = std::min(n - 1, focused_ + 1);
      break;
    case Qt::Key_R:
      setReference(focused_);
      break;
    case Qt::Key_T:
      setTarget(focused_);
      break;
    default:
      return QWidget::keyPressEvent(event);
  }
  update();
}

}  // namespace rivage
