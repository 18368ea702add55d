#include "app/gui/comparison_controller.h"

#include <QDate>
#include <QDockWidget>
#include <QEvent>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QUnhandledException>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cstdlib>

#include "app/gui/cost_matrix_folder.h"
#include "core/compare/pair_files.h"
#include "core/project/project.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"
#include "widgets/map/trajectory_map_view.h"
#include "widgets/plots/cost_matrix_view.h"
#include "widgets/plots/quality_plot.h"
#include "widgets/timeline/project_timeline.h"
#include "widgets/viewers/flicker_panel.h"
#include "widgets/viewers/flicker_view.h"
#include "widgets/viewers/image_cache.h"
#include "widgets/viewers/side_by_side_view.h"

namespace rivage {

struct ComparisonController::PairPaths {
  QString a;       // the reference frame's image
  QString b;       // the target frame's image, as recorded
  QString warped;  // the target warped onto the reference
  QString flow;    // .flo from A to B
  QString a_label;
  QString b_label;
};

ComparisonController::ComparisonController(SurveyModel* model, TimeCursor* cursor, Views views,
                                           QObject* parent)
    : QObject(parent), model_(model), cursor_(cursor), views_(views), cache_(new ImageCache) {
  cache_->setParent(this);
  connect(cache_, &ImageCache::ready, this, [this] {
    if (!shown_) present();
  });
  connect(views_.flicker, &FlickerPanel::registeredChanged, this,
          &ComparisonController::invalidate);
  // A viewer that was off screen when the pair changed is filled as it comes on screen: as
  // its dock's tab is picked (a tab behind another stays "visible" to Qt, with nothing of it
  // on screen), or as it is shown.
  for (QWidget* viewer :
       {static_cast<QWidget*>(views_.flicker), static_cast<QWidget*>(views_.side)}) {
    viewer->installEventFilter(this);
    if (auto* dock = qobject_cast<QDockWidget*>(viewer->parentWidget()))
      connect(dock, &QDockWidget::visibilityChanged, this, [this, viewer](bool visible) {
        if (visible) viewerShown(viewer);
      });
  }
  for (QObject* source :
       {static_cast<QObject*>(views_.flicker), static_cast<QObject*>(views_.side)}) {
    connect(source, SIGNAL(nextRequested()), this, SLOT(next()));
    connect(source, SIGNAL(previousRequested()), this, SLOT(previous()));
  }
  connect(views_.matrix, &CostMatrixView::cellClicked, this, [this](int row, int) {
    // The pair of the view set nearest to that frame of A.
    if (pairs_.empty() || current() == nullptr || row >= static_cast<int>(matrix_a_seqs_.size()))
      return;
    const int a = surveyIndex(QString::fromStdString(current()->a));
    const int frame = frameOfSeq(a, matrix_a_seqs_[row]);
    int best = 0;
    for (int k = 0; k < static_cast<int>(pairs_.size()); ++k)
      if (std::abs(frameOfSeq(a, pairs_[k].a_seq) - frame) <
          std::abs(frameOfSeq(a, pairs_[best].a_seq) - frame))
        best = k;
    showPair(current()->id, best);
  });
  // Picking on the timeline opens the newest comparison of the picked pair of surveys.
  const auto picked = [this] {
    if (syncing_timeline_) return;
    const auto found = comparisonsOf(views_.timeline->reference(), views_.timeline->target());
    if (!found.empty()) showPair(found.back().id, 0);
  };
  connect(views_.timeline, &ProjectTimeline::referenceChanged, this, picked);
  connect(views_.timeline, &ProjectTimeline::targetChanged, this, picked);
}

ComparisonController::~ComparisonController() = default;

void ComparisonController::setProject(std::shared_ptr<project::Project> project) {
  project_ = std::move(project);
  matrix_from_file_ = false;
  frame_of_seq_.clear();
  current_ = -1;
  pairs_.clear();
  views_.map->setComparison(-1, -1, {});
  reload();
}

void ComparisonController::reload() {
  const qint64 id = current() ? current()->id : 0;
  comparisons_.clear();
  if (project_) comparisons_ = project_->Comparisons();
  current_ = -1;
  for (int i = 0; i < static_cast<int>(comparisons_.size()); ++i)
    if (comparisons_[i].id == id) current_ = i;
  if (current_ >= 0) pairs_ = project_->Pairs(id);
  refreshTimeline();
  refreshQuality();
}

const project::ComparisonRecord* ComparisonController::current() const {
  return current_ >= 0 ? &comparisons_[current_] : nullptr;
}

int ComparisonController::pairCount() const { return static_cast<int>(pairs_.size()); }

int ComparisonController::surveyIndex(const QString& id) const {
  for (int i = 0; i < model_->count(); ++i)
    if (QString::fromStdString(model_->survey(i).id) == id) return i;
  return -1;
}

std::vector<project::ComparisonRecord> ComparisonController::comparisonsOf(int a, int b) const {
  std::vector<project::ComparisonRecord> found;
  if (a < 0 || b < 0) return found;
  for (const project::ComparisonRecord& c : comparisons_)
    if (c.a == model_->survey(a).id && c.b == model_->survey(b).id) found.push_back(c);
  return found;
}

QString ComparisonController::showComparison(const QString& a, const QString& b, int pair) {
  for (const QString& id : {a, b})
    if (surveyIndex(id) < 0) return tr("unknown survey '%1' (not in the project)").arg(id);
  const auto found = comparisonsOf(surveyIndex(a), surveyIndex(b));
  if (found.empty())
    return tr("no comparison of %2 onto %1 in the project (run: rivage-cli compare P.rivage %1 %2)")
        .arg(a, b);
  return showPair(found.back().id, pair);
}

QString ComparisonController::showPair(qint64 id, int pair) {
  int index = -1;
  for (int i = 0; i < static_cast<int>(comparisons_.size()); ++i)
    if (comparisons_[i].id == id) index = i;
  if (index < 0) return tr("unknown comparison %1").arg(id);
  // Stepping within the comparison shown reads nothing (reload() refreshes it); another
  // comparison, or a pair beyond those read (one still running), is read from the project.
  std::vector<project::PairRecord> pairs;
  if (index == current_ && pair >= 0 && pair < pairCount())
    pairs = std::move(pairs_);
  else
    pairs = project_->Pairs(id);
  if (pair < 0 || pair >= static_cast<int>(pairs.size()))
    return tr("comparison %1 has no pair %2 (it has %n pair(s), from 0)", nullptr,
              static_cast<int>(pairs.size()))
        .arg(id)
        .arg(pair);
  const bool changed_comparison = index != current_;
  current_ = index;
  pairs_ = std::move(pairs);
  const project::ComparisonRecord& c = comparisons_[current_];
  syncing_timeline_ = true;
  views_.timeline->setReference(surveyIndex(QString::fromStdString(c.a)));
  views_.timeline->setTarget(surveyIndex(QString::fromStdString(c.b)));
  syncing_timeline_ = false;
  cursor_->setPair(id, pair);
  const int a = surveyIndex(QString::fromStdString(c.a));
  const int frame = frameOfSeq(a, pairs_[pair].a_seq);
  if (a >= 0 && frame >= 0) cursor_->setCurrent(a, frame);
  if (changed_comparison) {
    refreshMatrix();
    std::vector<int> frames;
    for (const project::PairRecord& p : pairs_) frames.push_back(frameOfSeq(a, p.a_seq));
    views_.map->setComparison(a, surveyIndex(QString::fromStdString(c.b)), frames);
  }
  invalidate();
  return {};
}

void ComparisonController::next() {
  if (current() && cursor_->pair() + 1 < pairCount()) showPair(current()->id, cursor_->pair() + 1);
}

void ComparisonController::previous() {
  if (current() && cursor_->pair() > 0) showPair(current()->id, cursor_->pair() - 1);
}

int ComparisonController::frameOfSeq(int survey, seq_t seq) const {
  if (survey < 0 || survey >= model_->count()) return -1;
  auto& index = frame_of_seq_[survey];
  if (index.empty()) {
    const Survey& s = model_->survey(survey);
    for (int f = 0; f < static_cast<int>(s.frames.size()); ++f) index.emplace(s.frames[f].seq, f);
  }
  auto it = index.find(seq);
  return it == index.end() ? -1 : it->second;
}

ComparisonController::PairPaths ComparisonController::pathsOf(const project::PairRecord& p) const {
  PairPaths paths;
  const project::ComparisonRecord& c = comparisons_[current_];
  const int a = surveyIndex(QString::fromStdString(c.a));
  const int b = surveyIndex(QString::fromStdString(c.b));
  const int fa = frameOfSeq(a, p.a_seq), fb = frameOfSeq(b, p.b_seq);
  if (fa >= 0)
    paths.a = QString::fromStdString(model_->survey(a).ImagePath(model_->survey(a).frames[fa]));
  if (fb >= 0)
    paths.b = QString::fromStdString(model_->survey(b).ImagePath(model_->survey(b).frames[fb]));
  if (!p.warp.empty()) paths.warped = QString::fromStdString(project_->CachePath(p.warp));
  if (!p.flow.empty()) paths.flow = QString::fromStdString(project_->CachePath(p.flow));
  paths.a_label = tr("%1 · image %2 (reference)").arg(QString::fromStdString(c.a)).arg(p.a_seq);
  paths.b_label = tr("%1 · image %2 (target)").arg(QString::fromStdString(c.b)).arg(p.b_seq);
  return paths;
}

void ComparisonController::invalidate() {
  ++serial_;
  shown_ = false;
  present();
}

bool ComparisonController::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Show) viewerShown(static_cast<QWidget*>(watched));
  return false;
}

void ComparisonController::viewerShown(QWidget* viewer) {
  if ((viewer == views_.flicker && flicker_serial_ != serial_) ||
      (viewer == views_.side && side_serial_ != serial_)) {
    shown_ = false;
    present();
  }
}

void ComparisonController::present() {
  if (current() == nullptr || cursor_->pair() < 0 || cursor_->pair() >= pairCount()) return;
  const project::PairRecord& pair = pairs_[cursor_->pair()];
  const PairPaths paths = pathsOf(pair);
  const bool registered = views_.flicker->registered();
  const QString second = registered ? paths.warped : paths.b;
  // Everything the pair needs is queued at once, the flicker's images first; only what the
  // viewers on screen show is waited for (a hidden one is filled when it is shown), so the
  // usual layout waits for two decodes, not four.
  cache_->prefetch({paths.a, second, paths.b, paths.flow});
  const auto on_screen = [](QWidget* w) { return w->isVisible() && !w->visibleRegion().isEmpty(); };
  const bool side_on = on_screen(views_.side);
  const bool flicker_on = on_screen(views_.flicker) || !side_on;
  const QString quality = QString::fromUtf8(project::QualityName(pair.quality));
  views_.flicker->setPairText(tr("Comparison %1 · pair %2 of %3 · %4")
                                  .arg(current()->id)
                                  .arg(cursor_->pair())
                                  .arg(pairCount())
                                  .arg(quality));
  const auto settled = [&](std::initializer_list<QString> list) {
    for (const QString& path : list)
      if (!path.isEmpty() && !cache_->contains(path)) return false;
    return true;
  };
  const auto problems = [&](std::initializer_list<QString> list) {
    QStringList found;
    for (const QString& path : list)
      if (!cache_->error(path).isEmpty()) found << cache_->error(path);
    if (paths.a.isEmpty())
      found << tr("frame %1 of the reference is not in the survey").arg(pair.a_seq);
    return found.join(QLatin1Char('\n'));
  };
  bool waiting = false;
  if (flicker_on && flicker_serial_ != serial_) {
    if (!settled({paths.a, second})) {
      views_.flicker->view()->setMessage(tr("Loading…"));
      waiting = true;  // ImageCache::ready comes back here
    } else if (time_lapse_) {
      QStringList lapse, labels;
      timeLapseImages(paths, &lapse, &labels);
      std::vector<QImage> images;
      for (const QString& path : lapse) images.push_back(cache_->image(path));
      if (std::all_of(lapse.begin(), lapse.end(),
                      [&](const QString& path) { return settled({path}); })) {
        views_.flicker->view()->setImages(images, labels);
        views_.flicker->view()->setMessage(QString());
        flicker_serial_ = serial_;
      } else {
        views_.flicker->view()->setMessage(tr("Loading…"));
        waiting = true;
      }
    } else {
      views_.flicker->view()->setImages(
          {cache_->image(paths.a), cache_->image(second)},
          {paths.a_label, registered ? paths.b_label + tr(", registered") : paths.b_label});
      views_.flicker->view()->setMessage(problems({paths.a, second}));
      flicker_serial_ = serial_;
    }
  }
  if (side_on && side_serial_ != serial_) {
    if (!settled({paths.a, second, paths.b, paths.flow})) {
      views_.side->setMessage(tr("Loading…"));
      waiting = true;
    } else {
      const QImage b = cache_->image(paths.b);
      views_.side->setPair(cache_->image(paths.a), b.isNull() ? cache_->image(second) : b,
                           cache_->flow(paths.flow), paths.a_label, paths.b_label);
      views_.side->setMessage(problems({paths.a, second, paths.b, paths.flow}));
      side_serial_ = serial_;
    }
  }
  markMatrixCurrent();
  if (waiting) return;
  shown_ = true;
  emit pairShownChanged(true);
  prefetchAround();
}

void ComparisonController::setTimeLapse(bool on) {
  time_lapse_ = on;
  invalidate();
}

void ComparisonController::timeLapseImages(const PairPaths& current, QStringList* paths,
                                           QStringList* labels) const {
  const project::ComparisonRecord& c = comparisons_[current_];
  const seq_t a_seq = pairs_[cursor_->pair()].a_seq;
  *paths << current.a;
  *labels << current.a_label;
  std::vector<std::pair<long, int>> order;  // (date of the target, comparison index)
  for (int i = 0; i < static_cast<int>(comparisons_.size()); ++i) {
    if (comparisons_[i].a != c.a) continue;
    const int b = surveyIndex(QString::fromStdString(comparisons_[i].b));
    order.emplace_back(
        b >= 0 && model_->survey(b).date ? model_->survey(b).date->DaysSinceEpoch() : 0, i);
  }
  std::sort(order.begin(), order.end());
  for (const auto& [day, i] : order) {
    for (const project::PairRecord& p : project_->Pairs(comparisons_[i].id)) {
      if (p.a_seq != a_seq || p.warp.empty()) continue;
      *paths << QString::fromStdString(project_->CachePath(p.warp));
      *labels << tr("%1 registered onto %2 · image %3")
                     .arg(QString::fromStdString(comparisons_[i].b), QString::fromStdString(c.a))
                     .arg(p.b_seq);
      break;
    }
  }
}

void ComparisonController::prefetchAround() {
  // The next two pairs and the previous one, so that stepping finds them decoded.
  const int k = cursor_->pair();
  for (int d : {1, 2, -1}) {
    if (k + d < 0 || k + d >= pairCount()) continue;
    const PairPaths p = pathsOf(pairs_[k + d]);
    cache_->prefetch({p.a, views_.flicker->registered() ? p.warped : p.b, p.b, p.flow});
  }
}

void ComparisonController::refreshTimeline() {
  std::vector<TimelineSurvey> surveys;
  for (int i = 0; i < model_->count(); ++i) {
    const Survey& s = model_->survey(i);
    surveys.push_back({QString::fromStdString(s.id),
                       s.date ? QDate(s.date->year, s.date->month, s.date->day) : QDate()});
  }
  views_.timeline->setSurveys(surveys);
  std::vector<TimelineComparison> comparisons;
  for (const project::ComparisonRecord& c : comparisons_) {
    const project::QualityCounts q = project_->CountQuality(c.id);
    comparisons.push_back({c.id, surveyIndex(QString::fromStdString(c.a)),
                           surveyIndex(QString::fromStdString(c.b)), q.precise, q.coarse,
                           q.misaligned, c.status == project::ComparisonStatus::kRunning});
  }
  views_.timeline->setComparisons(comparisons);
}

void ComparisonController::refreshQuality() {
  std::vector<ComparisonQuality> points;
  for (const project::ComparisonRecord& c : comparisons_) {
    const int a = surveyIndex(QString::fromStdString(c.a)),
              b = surveyIndex(QString::fromStdString(c.b));
    if (a < 0 || b < 0 || !model_->survey(a).date || !model_->survey(b).date) continue;
    const project::QualityCounts q = project_->CountQuality(c.id);
    const double weeks = std::abs(model_->survey(b).date->DaysSinceEpoch() -
                                  model_->survey(a).date->DaysSinceEpoch()) /
                         7.0;
    points.push_back(
        {QString::fromStdString(c.a + " → " + c.b), weeks, q.precise, q.coarse, q.misaligned});
  }
  views_.quality->setComparisons(points);
}

void ComparisonController::setCostMatrix(const CostMatrix& matrix, std::vector<seq_t> a_seqs,
                                         std::vector<seq_t> b_seqs, const QString& a_name,
                                         const QString& b_name) {
  matrix_from_file_ = true;
  matrix_a_seqs_ = std::move(a_seqs);
  matrix_b_seqs_ = std::move(b_seqs);
  views_.matrix->setMatrix(matrix, a_name, b_name);
  markMatrixCurrent();
}

void ComparisonController::refreshMatrix() {
  if (matrix_from_file_) return;  // the user's matrix.csv stays until another is opened
  ++matrix_generation_;
  matrix_a_seqs_.clear();
  matrix_b_seqs_.clear();
  const project::ComparisonRecord* c = current();
  if (c == nullptr) return views_.matrix->setMatrix(CostMatrix(), {}, {});
  const QString a_name = QString::fromStdString(c->a), b_name = QString::fromStdString(c->b);
  // The whole matrix that compare stored beside the alignment, read off the GUI thread.
  const std::string dir = project_->CachePath(compare::AlignmentFilesDir(c->alignment));
  if (c->alignment != 0 && FileExists(JoinPath(dir, compare::kAlignmentMatrixFile))) {
    views_.matrix->setMatrix(CostMatrix(), a_name, b_name);
    auto* watcher = new QFutureWatcher<CostMatrixFolder>(this);
    const int generation = matrix_generation_;
    connect(watcher, &QFutureWatcher<CostMatrixFolder>::finished, this,
            [this, watcher, generation, a_name, b_name] {
              watcher->deleteLater();
              if (generation != matrix_generation_ || matrix_from_file_) return;  // moved on
              QString why;
              try {
                CostMatrixFolder read = watcher->result();
                matrix_a_seqs_ = std::move(read.a_seqs);
                matrix_b_seqs_ = std::move(read.b_seqs);
                views_.matrix->setMatrix(read.matrix, a_name, b_name);
                markMatrixCurrent();
                return;
              } catch (const QUnhandledException& e) {  // the worker's rivage::Error, wrapped
                why = tr("unreadable cost matrix");
                try {
                  if (e.exception()) std::rethrow_exception(e.exception());
                } catch (const std::exception& inner) {
                  why = QString::fromUtf8(inner.what());
                }
              } catch (const std::exception& e) {
                why = QString::fromUtf8(e.what());
              }
              // Said (problems panel), not dropped; the panel shows the path instead.
              emit matrixError(why);
              showPathMatrix();
            });
    watcher->setFuture(QtConcurrent::run([dir] { return ReadCostMatrixFolder(dir); }));
    return;
  }
  showPathMatrix();
}

void ComparisonController::showPathMatrix() {
  // The coarse alignment's matches over A's and B's frames; costs are known on the path.
  const project::ComparisonRecord* c = current();
  CostMatrix m;
  const int a = surveyIndex(QString::fromStdString(c->a)),
            b = surveyIndex(QString::fromStdString(c->b));
  matrix_a_seqs_.clear();
  matrix_b_seqs_.clear();
  m.a_frames = static_cast<int>(model_->survey(a).frames.size());
  m.b_frames = static_cast<int>(model_->survey(b).frames.size());
  for (const Frame& f : model_->survey(a).frames) matrix_a_seqs_.push_back(f.seq);
  for (const Frame& f : model_->survey(b).frames) matrix_b_seqs_.push_back(f.seq);
  m.cost.assign(static_cast<size_t>(m.a_frames) * m.b_frames,
                std::numeric_limits<float>::quiet_NaN());
  if (c->alignment != 0) {
    if (const auto alignment = project_->FindAlignment(c->alignment)) {
      for (const align::FrameMatch& match : alignment->matches) {
        const int i = frameOfSeq(a, match.a_seq), j = frameOfSeq(b, match.b_seq);
        if (i < 0 || j < 0) continue;
        m.path.emplace_back(i, j);
        m.cost[static_cast<size_t>(i) * m.b_frames + j] = static_cast<float>(match.score);
      }
    }
  }
  views_.matrix->setMatrix(m, QString::fromStdString(c->a), QString::fromStdString(c->b));
  markMatrixCurrent();
}

void ComparisonController::markMatrixCurrent() {
  if (current() == nullptr || cursor_->pair() < 0 || cursor_->pair() >= pairCount())
    return views_.matrix->setCurrent(-1, -1);
  // The row and column nearest to the pair's frames: a stored matrix samples A every few
  // seconds, and the local search may have moved the pair off its row.
  const auto nearest = [](const std::vector<seq_t>& seqs, seq_t seq) {
    int best = -1;
    for (int i = 0; i < static_cast<int>(seqs.size()); ++i)
      if (best < 0 || std::llabs(seqs[i] - seq) < std::llabs(seqs[best] - seq)) best = i;
    return best;
  };
  const project::PairRecord& pair = pairs_[cursor_->pair()];
  views_.matrix->setCurrent(nearest(matrix_a_seqs_, pair.a_seq),
                            nearest(matrix_b_seqs_, pair.b_seq));
}

}  // namespace rivage
