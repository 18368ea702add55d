#include "app/gui/label_controller.h"

#include <QKeyEvent>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QTabWidget>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>

#include "app/gui/comparison_controller.h"
#include "app/gui/label_undo.h"
#include "core/export/project_export.h"
#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "core/util/error.h"
#include "widgets/common/time_cursor.h"
#include "widgets/labels/changes_panel.h"
#include "widgets/labels/coarse_truth_panel.h"
#include "widgets/labels/correspondence_panel.h"
#include "widgets/labels/labeling_panel.h"
#include "widgets/labels/labeling_session.h"
#include "widgets/labels/shape_tool.h"
#include "widgets/labels/study_plot.h"
#include "widgets/map/trajectory_map_view.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/viewers/flicker_panel.h"
#include "widgets/viewers/flicker_view.h"
#include "widgets/viewers/side_by_side_view.h"

namespace rivage {
namespace {

using changes::Annotation;
using changes::ChangeCandidate;
using exports::ComparisonScene;
using exports::PrepareAcceptance;
using exports::PrepareAnnotation;
using exports::SuggestComparisonChanges;
using labels::AnnotationChange;
using labels::CandidateChange;
using labels::Label;
using labels::LabelAction;
using labels::LabelKind;
using labels::LabelStore;
using labels::PointMatch;

QColor SeverityColor(int severity) {
  return severity >= 3   ? QColor(255, 60, 60)
         : severity == 2 ? QColor(255, 150, 40)
                         : QColor(255, 230, 60);
}

// An annotation's outline on a canvas showing its own image (scaled to the canvas's size).
QPolygonF Outline(const Annotation& a, QSize canvas) {
  const double sx = a.image_width > 0 ? static_cast<double>(canvas.width()) / a.image_width : 1;
  const double sy = a.image_height > 0 ? static_cast<double>(canvas.height()) / a.image_height : 1;
  QPolygonF out;
  for (const Eigen::Vector2d& p : a.polygon) out << QPointF(p.x() * sx, p.y() * sy);
  return out;
}

}  // namespace

// Suggest on the window's task engine: the candidates of every pair of one comparison (the
// feedback checked before each pair), stored only when all are computed, so a cancelled run
// leaves the stored ones as they were.
class SuggestTask : public Task {
 public:
  SuggestTask(LabelController* owner, std::shared_ptr<project::Project> writer, qint64 comparison)
      : owner_(owner), writer_(std::move(writer)), comparison_(comparison) {}
  QString description() const override {
    return LabelController::tr("Suggest changes in comparison %1").arg(comparison_);
  }
  void run(Feedback& feedback) override {
    found_ =
        static_cast<int>(SuggestComparisonChanges(*writer_, comparison_, {}, &feedback).size());
  }
  void finished(bool ok, bool cancelled, const QString& error) override {
    if (!owner_) return;
    owner_->Report(ok          ? LabelController::tr("%n suggestion(s)", nullptr, found_)
                   : cancelled ? LabelController::tr("Suggest cancelled: nothing was stored")
                               : LabelController::tr("No suggestions: %1").arg(error));
    owner_->SuggestFinished(ok, cancelled, error);
  }

 private:
  QPointer<LabelController> owner_;
  std::shared_ptr<project::Project> writer_;
  qint64 comparison_;
  int found_ = 0;
};

LabelController::LabelController(TimeCursor* cursor, ComparisonController* comparisons, Views views,
                                 QObject* parent)
    : QObject(parent),
      cursor_(cursor),
      comparisons_(comparisons),
      views_(views),
      undo_(new LabelUndo(this)) {
  connect(undo_, &LabelUndo::applied, this, &LabelController::Applied);
  connect(undo_, &LabelUndo::failed, this,
          [this](const QString& message) { Report(tr("Not stored: %1").arg(message)); });
  root_ = new QWidget;
  auto* layout = new QVBoxLayout(root_);
  layout->setContentsMargins(4, 4, 4, 4);
  banner_ = new QLabel(root_);
  banner_->setObjectName(QStringLiteral("label_banner"));
  banner_->setWordWrap(true);
  banner_->setStyleSheet(
      QStringLiteral("background: #7a2b10; color: white; padding: 6px; font-weight: bold"));
  banner_->hide();
  layout->addWidget(banner_);
  tabs_ = new QTabWidget(root_);
  layout->addWidget(tabs_, 1);
  quality_box_ = new QWidget;
  quality_layout_ = new QVBoxLayout(quality_box_);
  quality_hint_ = new QLabel(
      tr("Show a registered pair of a project's comparison to label it: g precise, c coarse, "
         "b misaligned (typed in any viewer); Ctrl+Z undoes."),
      quality_box_);
  quality_hint_->setWordWrap(true);
  quality_layout_->addWidget(quality_hint_);
  quality_layout_->addStretch();
  tabs_->addTab(quality_box_, tr("Quality"));
  changes_ = new ChangesPanel;
  tabs_->addTab(changes_, tr("Changes"));
  coarse_ = new CoarseTruthPanel;
  tabs_->addTab(coarse_, tr("Coarse truth"));
  points_ = new CorrespondencePanel;
  tabs_->addTab(points_, tr("Correspondences"));
  study_ = new StudyPlot;
  tabs_->addTab(study_, tr("Study"));
  connect(tabs_, &QTabWidget::currentChanged, this, &LabelController::LoadTab);
  connect(coarse_, &CoarseTruthPanel::confirmed, this, &LabelController::StoreCoarseTruth);
  connect(points_, &CorrespondencePanel::labelled, this, &LabelController::StoreCorrespondence);

  flicker_tool_ = new ShapeTool(views_.flicker->view(), this);
  side_a_tool_ = new ShapeTool(views_.side->a(), this);
  side_b_tool_ = new ShapeTool(views_.side->b(), this);
  for (auto [tool, image] :
       {std::pair{flicker_tool_, 'a'}, {side_a_tool_, 'a'}, {side_b_tool_, 'b'}}) {
    ShapeTool* t = tool;
    const char side = image;
    connect(t, &ShapeTool::drawn, this, [this, t, side](const QPolygonF& polygon) {
      SetTool(0);
      annotate(side, polygon, t->canvas()->imageSize());
    });
    connect(t, &ShapeTool::kindChanged, this, [this](ShapeTool::Kind kind) {
      if (kind == ShapeTool::Kind::kNone) {
        QSignalBlocker a(changes_->rectangleButton()), b(changes_->polygonButton());
        changes_->rectangleButton()->setChecked(false);
        changes_->polygonButton()->setChecked(false);
      }
    });
  }
  // The labelling keys work in whichever viewer has the focus, and in the dock.
  for (QObject* w : std::initializer_list<QObject*>{views_.flicker->view(), views_.side,
                                                    views_.side->a(), views_.side->b(), root_})
    w->installEventFilter(this);

  connect(cursor_, &TimeCursor::pairChanged, this, [this](qint64 comparison, int pair) {
    if (comparison != comparison_ || session_ == nullptr)
      OpenComparison(comparison);
    else
      session_->setCurrent(pair);
    RefreshOverlays();
    LoadTab();
  });
  connect(comparisons_, &ComparisonController::pairShownChanged, this, [this] {
    if (cursor_->comparison() != comparison_) OpenComparison(cursor_->comparison());
    RefreshOverlays();
  });
  connect(changes_, &ChangesPanel::candidateSelected, this, [this](qint64, int pair) {
    if (comparison_ > 0 && pair != cursor_->pair()) comparisons_->showPair(comparison_, pair);
    RefreshOverlays();
  });
  connect(changes_, &ChangesPanel::annotationSelected, this, [this](qint64, int pair) {
    if (comparison_ > 0 && pair != cursor_->pair()) comparisons_->showPair(comparison_, pair);
  });
  connect(changes_, &ChangesPanel::acceptRequested, this, &LabelController::Accept);
  connect(changes_, &ChangesPanel::rejectRequested, this, &LabelController::Reject);
  connect(changes_, &ChangesPanel::suggestRequested, this, &LabelController::Suggest);
  connect(changes_, &ChangesPanel::drawRequested, this, &LabelController::SetTool);
  connect(changes_, &ChangesPanel::editRequested, this, &LabelController::editAnnotation);
  connect(changes_, &ChangesPanel::deleteRequested, this, &LabelController::deleteAnnotation);
  setProject(nullptr);
}

// The session and tools are children of this object; the dock owns the widgets.
LabelController::~LabelController() = default;

bool LabelController::writable() const { return writer_ && !writer_->read_only(); }

QString LabelController::banner() const {
  return banner_->isHidden() ? QString() : banner_->text();
}

QString LabelController::Author() const { return qEnvironmentVariable("USER"); }

void LabelController::setProject(std::shared_ptr<project::Project> writer) {
  CloseSession();
  undo_->setJournal(nullptr, Author());
  comparison_ = 0;
  scene_.reset();
  scene_comparison_ = 0;
  store_.reset();
  writer_ = std::move(writer);
  if (writer_) {
    try {
      store_ = std::make_unique<LabelStore>(writer_.get());
    } catch (const Error& e) {
      Report(QString::fromUtf8(e.what()));
    }
  }
  // The undo stack only where it can be replayed.
  if (store_ && writable()) undo_->setJournal(store_.get(), Author());
  banner_->setVisible(writer_ && writer_->read_only());
  if (writer_ && writer_->read_only()) {
    banner_->setText(
        tr("Read-only: %1. Labels and annotations are disabled; close the project in the "
           "other process and open it again to label.")
            .arg(QString::fromStdString(writer_->notice())));
  }
  changes_->setWritable(writable() && store_ != nullptr);
  coarse_->setWritable(writable());
  points_->setWritable(writable());
  coarse_->setSurveys(nullptr, nullptr, 0);
  coarse_comparison_ = 0;
  points_pair_ = {0, -1};
  RefreshStudy();
  RefreshCategories();
  RefreshChanges();
  if (cursor_->comparison() > 0) OpenComparison(cursor_->comparison());
  RefreshOverlays();
}

void LabelController::CloseSession() {
  if (quality_panel_) {
    quality_panel_->hide();
    quality_panel_->deleteLater();
    quality_panel_ = nullptr;
  }
  if (session_) {
    session_->disconnect(this);
    session_->deleteLater();
    session_ = nullptr;
  }
  quality_hint_->show();
}

void LabelController::OpenComparison(qint64 id) {
  CloseSession();
  comparison_ = id;
  // The coarse-truth panel points into the scene of the comparison it was given.
  coarse_->setSurveys(nullptr, nullptr, 0);
  coarse_comparison_ = 0;
  RefreshChanges();
  if (!store_ || id <= 0) return;
  std::vector<LabelingPair> pairs;
  try {
    const auto comparison = writer_->FindComparison(id);
    if (!comparison) return;
    for (const project::PairRecord& p : writer_->Pairs(id))
      pairs.push_back({p.index, comparison->a, comparison->b, p.a_seq, p.b_seq});
    if (pairs.empty()) return;
    session_ = new LabelingSession(store_.get(), id, std::move(pairs), Author(), this);
    session_->setUndoStack(undo_->stack());
    session_->setPusher([this](LabelAction action) {
      QString error;
      if (undo_->push(std::move(action), &error)) return true;
      emit session_->failed(error);
      return false;
    });
  } catch (const Error& e) {
    Report(QString::fromUtf8(e.what()));
    return;
  }
  quality_panel_ = new LabelingPanel(session_, quality_box_);
  quality_panel_->setEnabled(writable());
  quality_layout_->insertWidget(0, quality_panel_);
  quality_hint_->hide();
  if (cursor_->pair() >= 0) session_->setCurrent(cursor_->pair());
  connect(session_, &LabelingSession::currentChanged, this, [this](int pair) {
    if (pair != cursor_->pair()) comparisons_->showPair(comparison_, pair);
  });
  // Space in the dock: side by side (in the flicker viewer Space flips, as before).
  connect(session_, &LabelingSession::sideBySideToggled, this, [this] {
    QWidget* side = views_.side;
    while (side && !side->inherits("QDockWidget")) side = side->parentWidget();
    if (side) {
      side->show();
      side->raise();
    }
  });
}

bool LabelController::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::KeyPress) return QObject::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  const bool undo = key->matches(QKeySequence::Undo), redo = key->matches(QKeySequence::Redo);
  const bool label = session_ != nullptr && LabelingSession::QualityOfKey(key).has_value();
  if ((!label && !undo && !redo) || !writer_) return QObject::eventFilter(watched, event);
  if (!writable()) {
    Report(banner());
    return true;
  }
  // The one stack: the last action of any tool.
  if (undo) undo_->stack()->undo();
  if (redo) undo_->stack()->redo();
  return undo || redo || session_->handleKey(key);
}

bool LabelController::Push(LabelAction action, LabelAction* stored) {
  QString error;
  const auto done = undo_->push(std::move(action), &error);
  if (!done) {
    Report(tr("Not stored: %1").arg(error));
    return false;
  }
  if (stored) *stored = *done;
  return true;
}

void LabelController::Applied(const LabelAction& action, bool replayed, bool undone) {
  if (session_) {
    session_->refresh();
    // Undo and redo show the pair whose label they changed.
    if (replayed && action.HasLabel() && action.after.kind == LabelKind::kQuality &&
        action.after.comparison == comparison_)
      session_->setCurrent(action.after.pair);
  }
  if (action.HasLabel()) RefreshStudy();
  if (action.annotation || action.candidate) {
    RefreshCategories();
    RefreshChanges();
    RefreshOverlays();
  }
  if (replayed) {
    const QString what = QString::fromStdString(action.text);
    Report(undone ? tr("Undone: %1").arg(what) : tr("Redone: %1").arg(what));
  }
}

void LabelController::RefreshCategories() {
  if (!store_) return;
  QStringList categories;
  try {
    for (const std::string& c : store_->Categories()) categories << QString::fromStdString(c);
  } catch (const Error& e) {
    Report(QString::fromUtf8(e.what()));
    return;
  }
  changes_->setCategories(categories);
}

void LabelController::Report(const QString& message) { changes_->setStatus(message); }

const ComparisonScene* LabelController::Scene() {
  if (scene_ && scene_comparison_ == comparison_) return scene_.get();
  scene_.reset();
  if (!writer_ || comparison_ <= 0) return nullptr;
  try {
    scene_ = std::make_unique<ComparisonScene>(*writer_, comparison_);
    scene_comparison_ = comparison_;
  } catch (const Error& e) {
    Report(tr("Cannot place annotations: %1").arg(QString::fromUtf8(e.what())));
  }
  return scene_.get();
}

void LabelController::RefreshChanges() {
  std::vector<CandidateRow> candidates;
  std::vector<AnnotationRow> annotations;
  std::vector<QPointF> places;
  if (store_) {
    try {
      if (comparison_ > 0) {
        for (const ChangeCandidate& c : store_->Candidates(comparison_))
          candidates.push_back({c.id, c.pair, c.score, QString::fromStdString(c.status)});
      }
      for (const Annotation& a : store_->Annotations()) {
        if (a.place.allFinite()) places.emplace_back(a.place.x(), a.place.y());
        if (a.comparison != comparison_) continue;
        annotations.push_back({a.id, a.pair, QLatin1Char(a.image),
                               QString::fromStdString(a.category), a.severity,
                               QString::fromStdString(a.note)});
      }
    } catch (const Error& e) {
      Report(QString::fromUtf8(e.what()));
    }
  }
  changes_->setCandidates(candidates);
  changes_->setAnnotations(annotations);
  if (views_.map) views_.map->setAnnotationPlaces(places);
}

void LabelController::RefreshOverlays() {
  std::vector<OverlayShape> on_a, on_b;
  const int k = cursor_->pair();
  const auto pair =
      store_ && comparison_ > 0 && k >= 0 ? writer_->FindPair(comparison_, k) : std::nullopt;
  const auto comparison = pair ? writer_->FindComparison(comparison_) : std::nullopt;
  if (pair && comparison) {
    const QSize size_a = views_.flicker->view()->imageSize();
    const QSize size_b = views_.side->b()->imageSize();
    try {
      for (const Annotation& a : store_->Annotations()) {
        for (const char side : {'a', 'b'}) {
          const std::string& survey = side == 'a' ? comparison->a : comparison->b;
          const int64_t seq = side == 'a' ? pair->a_seq : pair->b_seq;
          std::vector<OverlayShape>& shapes = side == 'a' ? on_a : on_b;
          OverlayShape shape;
          shape.color = SeverityColor(a.severity);
          shape.text = QString::fromStdString(a.category);
          if (a.survey == survey && a.frame_seq == seq) {
            shape.polygon = Outline(a, side == 'a' ? size_a : size_b);
          } else if (a.place.allFinite()) {
            // Another survey's or frame's annotation of a place this frame sees: its polygon
            // reprojected through its place, or (drawn on a third survey's frame, no pose to
            // start from) a square where the place projects.
            const ComparisonScene* scene = Scene();
            if (!scene) continue;
            const QSize size = side == 'a' ? size_a : size_b;
            const int width = side == 'a' ? scene->a().camera.width : scene->b().camera.width;
            const double s = width > 0 && size.width() > 0 ? size.width() / double(width) : 1.0;
            if (const auto outline = scene->OutlineIn(a, side, seq)) {
              if (outline->empty()) continue;
              for (const Eigen::Vector2d& p : *outline)
                shape.polygon << QPointF(p.x() * s, p.y() * s);
            } else {
              const auto pixel = scene->PixelOf(side, seq, a.place);
              if (!pixel) continue;
              const QPointF c(pixel->x() * s, pixel->y() * s);
              const double r = 18;
              shape.polygon = QPolygonF(QRectF(c - QPointF(r, r), c + QPointF(r, r)));
            }
            shape.text += tr(" (#%1, survey %2)").arg(a.id).arg(QString::fromStdString(a.survey));
          } else {
            continue;
          }
          shapes.push_back(shape);
        }
      }
      for (const ChangeCandidate& c : store_->Candidates(comparison_)) {
        if (c.pair != k || c.status != "open") continue;
        OverlayShape shape;
        const cv::Rect& r = c.bbox;
        shape.polygon = QPolygonF(QRectF(r.x, r.y, r.width, r.height));
        shape.dashed = true;
        const bool selected = c.id == changes_->selectedCandidate();
        shape.color = selected ? QColor(0, 255, 140) : QColor(120, 200, 255);
        shape.text = tr("suggestion #%1").arg(c.id);
        on_a.push_back(shape);
      }
    } catch (const Error& e) {
      Report(QString::fromUtf8(e.what()));
    }
  }
  flicker_tool_->setShapes(on_a);
  side_a_tool_->setShapes(on_a);
  side_b_tool_->setShapes(on_b);
}

qint64 LabelController::annotate(char image, const QPolygonF& polygon, QSize image_size) {
  if (!writable() || !store_) {
    Report(writer_ ? banner() : tr("Open a project file to annotate"));
    return 0;
  }
  if (comparison_ <= 0 || cursor_->pair() < 0) {
    Report(tr("Show a pair of a comparison first"));
    return 0;
  }
  if (changes_->category().isEmpty()) {
    Report(tr("Choose or type a category first"));
    return 0;
  }
  Annotation a;
  a.comparison = comparison_;
  a.pair = cursor_->pair();
  a.image = image;
  for (const QPointF& p : polygon) a.polygon.emplace_back(p.x(), p.y());
  a.image_width = image_size.width();
  a.image_height = image_size.height();
  a.category = changes_->category().toStdString();
  a.note = changes_->note().toStdString();
  a.severity = changes_->severity();
  a.author = Author().toStdString();
  LabelAction action;
  action.text = tr("Draw %1 on pair %2").arg(changes_->category()).arg(a.pair).toStdString();
  try {
    action.annotation = AnnotationChange{std::nullopt, PrepareAnnotation(*writer_, a, Scene())};
  } catch (const Error& e) {
    Report(tr("Not stored: %1").arg(QString::fromUtf8(e.what())));
    return 0;
  }
  LabelAction stored;
  if (!Push(std::move(action), &stored)) return 0;
  const qint64 id = stored.annotation->after->id;
  Report(tr("Annotation %1 stored (%2, pair %3, image %4)")
             .arg(id)
             .arg(changes_->category())
             .arg(a.pair)
             .arg(QLatin1Char(image)));
  changes_->setNote(QString());
  return id;
}

std::optional<Annotation> LabelController::Existing(qint64 id) {
  try {
    if (auto a = store_->FindAnnotation(id)) return a;
    Report(tr("Annotation %1 is not in the project").arg(id));
  } catch (const Error& e) {
    Report(tr("Not stored: %1").arg(QString::fromUtf8(e.what())));
  }
  return std::nullopt;
}

bool LabelController::editAnnotation(qint64 id) {
  if (!writable() || !store_) return false;
  if (changes_->category().isEmpty()) {
    Report(tr("Choose or type a category first"));
    return false;
  }
  const std::optional<Annotation> before = Existing(id);
  if (!before) return false;
  Annotation after = *before;
  after.category = changes_->category().toStdString();
  after.note = changes_->note().toStdString();
  after.severity = changes_->severity();
  LabelAction action;
  action.annotation = AnnotationChange{before, after};
  action.text = tr("Edit annotation %1").arg(id).toStdString();
  if (!Push(std::move(action))) return false;
  Report(tr("Annotation %1 saved").arg(id));
  return true;
}

bool LabelController::deleteAnnotation(qint64 id) {
  if (!writable() || !store_) return false;
  const std::optional<Annotation> before = Existing(id);
  if (!before) return false;
  LabelAction action;
  action.annotation = AnnotationChange{before, std::nullopt};
  action.text = tr("Delete annotation %1").arg(id).toStdString();
  if (!Push(std::move(action))) return false;
  Report(tr("Annotation %1 deleted (Ctrl+Z brings it back)").arg(id));
  return true;
}

void LabelController::Accept(qint64 candidate) {
  if (!writable() || !store_ || comparison_ <= 0) return;
  if (changes_->category().isEmpty()) {
    Report(tr("Choose or type a category first"));
    return;
  }
  Annotation details;
  details.category = changes_->category().toStdString();
  details.note = changes_->note().toStdString();
  details.severity = changes_->severity();
  details.author = Author().toStdString();
  LabelAction action;
  try {
    const auto c = store_->FindCandidate(candidate);
    action.annotation = AnnotationChange{
        std::nullopt, PrepareAcceptance(*writer_, comparison_, candidate, details, Scene())};
    action.candidate = CandidateChange{candidate, c ? c->status : "open", "accepted"};
  } catch (const Error& e) {
    Report(tr("Not stored: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  action.text = tr("Accept suggestion %1").arg(candidate).toStdString();
  LabelAction stored;
  if (!Push(std::move(action), &stored)) return;
  Report(tr("Suggestion %1 accepted as annotation %2")
             .arg(candidate)
             .arg(stored.annotation->after->id));
}

void LabelController::Reject(qint64 candidate) {
  if (!writable() || !store_) return;
  LabelAction action;
  try {
    const auto c = store_->FindCandidate(candidate);
    if (!c) {
      Report(tr("Suggestion %1 is not in the project").arg(candidate));
      return;
    }
    action.candidate = CandidateChange{candidate, c->status, "rejected"};
  } catch (const Error& e) {
    Report(tr("Not stored: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  action.text = tr("Reject suggestion %1").arg(candidate).toStdString();
  if (Push(std::move(action))) Report(tr("Suggestion %1 rejected").arg(candidate));
}

void LabelController::Suggest() {
  if (!writable() || comparison_ <= 0 || suggest_task_ != 0 || views_.tasks == nullptr) return;
  changes_->suggestButton()->setEnabled(false);
  Report(tr("Looking for changes in comparison %1…").arg(comparison_));
  // On the engine's workers, with the status bar's progress and Cancel. The project
  // serialises its calls with this thread's.
  suggest_task_ = views_.tasks->addTask(std::make_unique<SuggestTask>(this, writer_, comparison_));
}

void LabelController::SuggestFinished(bool, bool, const QString&) {
  suggest_task_ = 0;
  changes_->suggestButton()->setEnabled(writable());
  RefreshChanges();
  RefreshOverlays();
}

bool LabelController::showTab(const QString& name) {
  const QStringList names = {QStringLiteral("quality"), QStringLiteral("changes"),
                             QStringLiteral("coarse"), QStringLiteral("points"),
                             QStringLiteral("study")};
  if (!names.contains(name)) return false;
  tabs_->setCurrentIndex(static_cast<int>(names.indexOf(name)));
  return true;
}

void LabelController::LoadTab() {
  QWidget* tab = tabs_->currentWidget();
  if (tab != coarse_ && tab != points_) return;
  const int k = cursor_->pair();
  const auto pair =
      store_ && comparison_ > 0 && k >= 0 ? writer_->FindPair(comparison_, k) : std::nullopt;
  if (!pair) return;
  const ComparisonScene* scene = Scene();
  if (scene == nullptr) return;
  const auto index_of = [](const Survey& s, int64_t seq) {
    for (int i = 0; i < static_cast<int>(s.frames.size()); ++i)
      if (s.frames[i].seq == seq) return i;
    return -1;
  };
  if (tab == coarse_ && coarse_comparison_ != comparison_) {
    // From the pair's reference frame; the person then moves on by the step.
    coarse_comparison_ = comparison_;
    coarse_->setSurveys(&scene->a(), &scene->b(), std::max(0, index_of(scene->a(), pair->a_seq)));
    RefreshStudy();
  }
  if (tab == points_ && points_pair_ != std::pair<qint64, int>{comparison_, k}) {
    points_pair_ = {comparison_, k};
    const int fa = index_of(scene->a(), pair->a_seq), fb = index_of(scene->b(), pair->b_seq);
    const QImage a =
        fa >= 0 ? QImage(QString::fromStdString(scene->a().ImagePath(scene->a().frames[fa])))
                : QImage();
    const QImage b =
        fb >= 0 ? QImage(QString::fromStdString(scene->b().ImagePath(scene->b().frames[fb])))
                : QImage();
    points_->setImages(a, b, tr("no image of frame %1").arg(pair->a_seq),
                       tr("no image of frame %1").arg(pair->b_seq));
  }
}

void LabelController::StoreCoarseTruth(int reference_frame, int target_frame, int start_frame,
                                       double seconds) {
  const ComparisonScene* scene = Scene();
  if (!writable() || !store_ || scene == nullptr) return;
  Label l;
  l.kind = LabelKind::kCoarseTruth;
  l.comparison = comparison_;
  l.a_survey = scene->a().id;
  l.b_survey = scene->b().id;
  l.a_seq = scene->a().frames.at(reference_frame).seq;
  l.b_seq = scene->b().frames.at(target_frame).seq;
  l.start_b_seq = start_frame >= 0 ? scene->b().frames.at(start_frame).seq : -1;
  l.value = "confirmed";
  l.seconds = seconds;
  const QString text = tr("Coarse truth: frame %1 of %2 is frame %3 of %4")
                           .arg(l.a_seq)
                           .arg(QString::fromStdString(l.a_survey))
                           .arg(l.b_seq)
                           .arg(QString::fromStdString(l.b_survey));
  StoreLabel(std::move(l), text);
}

void LabelController::StoreLabel(Label label, const QString& text) {
  label.author = Author().toStdString();
  LabelAction action;
  try {
    // Undo stores the target's previous label again (or clears it).
    action = labels::LabelActionFor(store_->Labels(), std::move(label), text.toStdString());
  } catch (const Error& e) {
    Report(tr("Not stored: %1").arg(QString::fromUtf8(e.what())));
    return;
  }
  if (Push(std::move(action))) Report(tr("Stored: %1").arg(text));
}

void LabelController::StoreCorrespondence(const std::vector<PointMatch>& points, bool failed,
                                          QSize a_size, QSize b_size, double seconds) {
  if (!writable() || !store_ || comparison_ <= 0 || cursor_->pair() < 0) return;
  Label l;
  l.kind = LabelKind::kCorrespondence;
  l.comparison = comparison_;
  l.pair = cursor_->pair();
  l.value = failed ? "failed" : "matched";
  l.points = points;
  l.a_width = a_size.width();
  l.a_height = a_size.height();
  l.b_width = b_size.width();
  l.b_height = b_size.height();
  l.seconds = seconds;
  const QString text =
      failed ? tr("Pair %1 marked failed").arg(l.pair)
             : tr("%n correspondence(s) on pair %1", nullptr, static_cast<int>(points.size()))
                   .arg(l.pair);
  StoreLabel(std::move(l), text);
}

void LabelController::RefreshStudy() {
  std::vector<Label> latest;
  if (store_) {
    try {
      latest = labels::LatestLabels(store_->Labels());
    } catch (const Error& e) {
      Report(QString::fromUtf8(e.what()));
    }
  }
  int interrupted = 0;
  const std::vector<double> times = labels::StudyTimes(latest, LabelKind::kCorrespondence,
                                                       labels::LabelTimeOptions(), &interrupted);
  study_->setData(labels::StudyDisplacements(latest), times, interrupted);
  int coarse = 0;
  for (const Label& l : latest)
    coarse += l.kind == LabelKind::kCoarseTruth && l.comparison == comparison_;
  coarse_->setCount(coarse);
}

void LabelController::SetTool(int tool) {
  const ShapeTool::Kind kind = tool == 1   ? ShapeTool::Kind::kRectangle
                               : tool == 2 ? ShapeTool::Kind::kPolygon
                                           : ShapeTool::Kind::kNone;
  for (ShapeTool* t : {flicker_tool_, side_a_tool_, side_b_tool_}) {
    QSignalBlocker block(t);
    t->setKind(writable() ? kind : ShapeTool::Kind::kNone);
  }
}

}  // namespace rivage
