#include "app/gui/label_controller.h"

#include <QKeyEvent>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QTabWidget>
#include <QThreadPool>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>

#include "app/gui/comparison_controller.h"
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
#include "widgets/viewers/flicker_panel.h"
#include "widgets/viewers/flicker_view.h"
#include "widgets/viewers/side_by_side_view.h"

namespace rivage {
namespace {

using changes::Annotation;
using changes::ChangeCandidate;
using exports::AcceptCandidate;
using exports::AnnotatePair;
using exports::ComparisonScene;
using exports::SuggestComparisonChanges;
using labels::Label;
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

LabelController::LabelController(TimeCursor* cursor, ComparisonController* comparisons, Views views,
                                 QObject* parent)
    : QObject(parent), cursor_(cursor), comparisons_(comparisons), views_(views) {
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
  setProject(nullptr);
}

// The session and tools are children of this object; the dock owns the widgets.
LabelController::~LabelController() = default;

bool LabelController::writable() const { return writer_ && !writer_->read_only(); }

QString LabelController::banner() const {
  return banner_->isHidden() ? QString() : banner_->text();
}

void LabelController::setProject(std::shared_ptr<project::Project> writer) {
  CloseSession();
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
  if (store_) {
    QStringList categories;
    for (const std::string& c : store_->Categories()) categories << QString::fromStdString(c);
    changes_->setCategories(categories);
  }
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
    session_ =
        new LabelingSession(store_.get(), id, std::move(pairs), qEnvironmentVariable("USER"), this);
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
  if (event->type() != QEvent::KeyPress || session_ == nullptr)
    return QObject::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  const bool label = LabelingSession::QualityOfKey(key).has_value();
  if (!label && !key->matches(QKeySequence::Undo) && !key->matches(QKeySequence::Redo))
    return QObject::eventFilter(watched, event);
  if (!writable()) {
    Report(banner());
    return true;
  }
  return session_->handleKey(key);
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
  a.author = qEnvironmentVariable("USER").toStdString();
  qint64 id = 0;
  try {
    id = AnnotatePair(*writer_, a, Scene());
  } catch (const Error& e) {
    Report(tr("Not stored: %1").arg(QString::fromUtf8(e.what())));
    return 0;
  }
  Report(tr("Annotation %1 stored (%2, pair %3, image %4)")
             .arg(id)
             .arg(changes_->category())
             .arg(a.pair)
             .arg(QLatin1Char(image)));
  changes_->setNote(QString());
  QStringList categories;
  for (const std::string& c : store_->Categories()) categories << QString::fromStdString(c);
  changes_->setCategories(categories);
  RefreshChanges();
  RefreshOverlays();
  return id;
}

void LabelController::Accept(qint64 candidate) {
  if (!writable() || comparison_ <= 0) return;
  if (changes_->category().isEmpty()) {
    Report(tr("Choose or type a category first"));
    return;
  }
  Annotation details;
  details.category = changes_->category().toStdString();
  details.note = changes_->note().toStdString();
  details.severity = changes_->severity();
  details.author = qEnvironmentVariable("USER").toStdString();
  try {
    const int64_t id = AcceptCandidate(*writer_, comparison_, candidate, details, Scene());
    Report(tr("Suggestion %1 accepted as annotation %2").arg(candidate).arg(id));
  } catch (const Error& e) {
    Report(tr("Not stored: %1").arg(QString::fromUtf8(e.what())));
  }
  RefreshChanges();
  RefreshOverlays();
}

void LabelController::Reject(qint64 candidate) {
  if (!writable() || !store_) return;
  try {
    store_->SetCandidateStatus(candidate, "rejected");
    Report(tr("Suggestion %1 rejected").arg(candidate));
  } catch (const Error& e) {
    Report(tr("Not stored: %1").arg(QString::fromUtf8(e.what())));
  }
  RefreshChanges();
  RefreshOverlays();
}

void LabelController::Suggest() {
  if (!writable() || comparison_ <= 0 || suggesting_) return;
  suggesting_ = true;
  changes_->suggestButton()->setEnabled(false);
  Report(tr("Looking for changes in comparison %1…").arg(comparison_));
  // On a thread of its own: it reads every pair's images. The project serialises the calls.
  std::shared_ptr<project::Project> writer = writer_;
  const qint64 id = comparison_;
  QPointer<LabelController> self(this);
  QThreadPool::globalInstance()->start([self, writer, id] {
    QString error;
    int found = 0;
    try {
      found = static_cast<int>(SuggestComparisonChanges(*writer, id, {}).size());
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
    }
    QMetaObject::invokeMethod(self, [self, error, found] {
      if (!self) return;
      self->suggesting_ = false;
      self->changes_->suggestButton()->setEnabled(self->writable());
      self->Report(error.isEmpty() ? tr("%n suggestion(s)", nullptr, found)
                                   : tr("No suggestions: %1").arg(error));
      self->RefreshChanges();
      self->RefreshOverlays();
    });
  });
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
  StoreLabel(std::move(l));
}

void LabelController::StoreLabel(Label label) {
  label.author = qEnvironmentVariable("USER").toStdString();
  try {
    store_->AddLabel(std::move(label));
  } catch (const Error& e) {
    Report(tr("Not stored: %1").arg(QString::fromUtf8(e.what())));
  }
  RefreshStudy();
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
  StoreLabel(std::move(l));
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
