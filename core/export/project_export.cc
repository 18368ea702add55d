#include "core/export/project_export.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "core/changes/geo.h"
#include "core/changes/reproject.h"
#include "core/compare/pair_files.h"
#include "core/compare/pair_registration.h"
#include "core/export/export_writers.h"
#include "core/flow/flicker_gif.h"
#include "core/flow/flow_tools.h"
#include "core/labels/label_io.h"
#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "core/slam/slam_result_reader.h"
#include "core/survey/survey_loader.h"
#include "core/util/atomic_output.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "core/util/file.h"
#include "core/util/image_io.h"
#include "core/util/text.h"

namespace rivage::exports {
namespace {

const Frame* FindFrame(const Survey& survey, int64_t seq) {
  for (const Frame& f : survey.frames) {
    if (f.seq == seq) return &f;
  }
  return nullptr;
}

const Frame& FrameOf(const Survey& survey, int64_t seq) {
  if (const Frame* f = FindFrame(survey, seq)) return *f;
  throw Error(
      StringPrintf("survey %s has no frame %lld", survey.id.c_str(), static_cast<long long>(seq)));
}

// A file of the staged export, its folder created.
std::string Out(const OutputFolder& folder, const std::string& relative) {
  const std::string path = folder.File(relative);
  CreateDirectories(std::filesystem::path(path).parent_path().string());
  return path;
}

std::string PairFolder(project::Project& project, const project::PairRecord& pair) {
  return std::filesystem::path(project.CachePath(pair.warp)).parent_path().string();
}

}  // namespace

struct ComparisonScene::State {
  Survey a, b;
  std::optional<slam::SlamMap> slam_a, slam_b;
  std::vector<Eigen::Vector3d> shore_a, shore_b;
  std::unique_ptr<changes::LocalToWgs84> geo;
};

namespace {

Survey LoadProjectSurvey(project::Project& project, const std::string& id) {
  const auto record = project.FindSurvey(id);
  if (!record) throw Error(project.path() + ": survey " + id + " is not in the project");
  ImportReport report;
  return LoadSurvey(record->root, &report);
}

std::optional<slam::SlamMap> LoadSlam(const Survey& survey, std::vector<Eigen::Vector3d>* shore) {
  const std::string dir = slam::SlamDirOf(survey.root);
  if (!slam::HasSlamMap(dir)) return std::nullopt;
  slam::SlamMap map = slam::ReadSlamMap(dir);
  for (const slam::SlamLandmarkRow& l : map.landmarks) {
    if (l.cls == LandmarkClass::kShore) shore->push_back(l.point);
  }
  return map;
}

}  // namespace

ComparisonScene::ComparisonScene(project::Project& project, int64_t comparison)
    : state_(std::make_unique<State>()) {
  const auto record = project.FindComparison(comparison);
  if (!record) {
    throw Error(StringPrintf("%s: comparison %lld does not exist", project.path().c_str(),
                             static_cast<long long>(comparison)));
  }
  state_->a = LoadProjectSurvey(project, record->a);
  state_->b = LoadProjectSurvey(project, record->b);
  state_->slam_a = LoadSlam(state_->a, &state_->shore_a);
  state_->slam_b = LoadSlam(state_->b, &state_->shore_b);
  state_->geo = std::make_unique<changes::LocalToWgs84>(state_->a.origin);
}

ComparisonScene::~ComparisonScene() = default;

const Survey& ComparisonScene::a() const { return state_->a; }
const Survey& ComparisonScene::b() const { return state_->b; }
const Survey& ComparisonScene::survey(char image) const {
  return image == 'b' ? state_->b : state_->a;
}

Eigen::Vector3d ComparisonScene::PlaceOf(char image, int64_t seq,
                                         const Eigen::Vector2d& pixel) const {
  const Survey& s = survey(image);
  const std::optional<slam::SlamMap>& slam = image == 'b' ? state_->slam_b : state_->slam_a;
  const Frame& frame = FrameOf(s, seq);
  const Rigid3d pose = compare::WorldFromCameraBySlam(s, frame, slam ? &*slam : nullptr);
  // Both surveys share the local frame: either shore map places a pixel.
  const std::vector<Eigen::Vector3d>& own = image == 'b' ? state_->shore_b : state_->shore_a;
  const std::vector<Eigen::Vector3d>& other = image == 'b' ? state_->shore_a : state_->shore_b;
  return changes::PlaceOfPixel(pixel, pose, s.camera, own.empty() ? other : own);
}

std::optional<Eigen::Vector2d> ComparisonScene::PixelOf(char image, int64_t seq,
                                                        const Eigen::Vector3d& place,
                                                        double max_depth_m) const {
  const Survey& s = survey(image);
  const Eigen::Vector3d in_camera = WorldFromCamera(image, seq).Inverse() * place;
  Eigen::Vector2d pixel;
  if (!place.allFinite() || in_camera.norm() > max_depth_m ||
      !s.camera.Project(in_camera, &pixel) || !s.camera.InImage(pixel))
    return std::nullopt;
  return pixel;
}

Rigid3d ComparisonScene::WorldFromCamera(char image, int64_t seq) const {
  const Survey& s = survey(image);
  const std::optional<slam::SlamMap>& slam = image == 'b' ? state_->slam_b : state_->slam_a;
  return compare::WorldFromCameraBySlam(s, FrameOf(s, seq), slam ? &*slam : nullptr);
}

std::optional<std::vector<Eigen::Vector2d>> ComparisonScene::OutlineIn(
    const changes::Annotation& annotation, char image, int64_t seq, double max_depth_m) const {
  char source = 0;
  if (annotation.survey == state_->a.id) source = 'a';
  if (annotation.survey == state_->b.id) source = 'b';  // the same survey twice: b's frames
  if (annotation.survey == state_->a.id && annotation.survey == state_->b.id)
    source = FindFrame(state_->a, annotation.frame_seq) ? 'a' : 'b';
  if (source == 0 || !FindFrame(survey(source), annotation.frame_seq)) return std::nullopt;
  // The polygon in pixels of its survey's camera (it was drawn on an image of that size).
  const CameraModel& camera = survey(source).camera;
  const double sx = annotation.image_width > 0 ? double(camera.width) / annotation.image_width : 1;
  const double sy =
      annotation.image_height > 0 ? double(camera.height) / annotation.image_height : 1;
  std::vector<Eigen::Vector2d> polygon;
  for (const Eigen::Vector2d& p : annotation.polygon) polygon.emplace_back(p.x() * sx, p.y() * sy);
  if (survey(source).id == survey(image).id && annotation.frame_seq == seq) return polygon;
  changes::ReprojectOptions options;
  options.max_depth_m = max_depth_m;
  return changes::ReprojectPolygon(polygon, WorldFromCamera(source, annotation.frame_seq), camera,
                                   annotation.place, WorldFromCamera(image, seq),
                                   survey(image).camera, options);
}

Eigen::Vector2d ComparisonScene::LonLat(const Eigen::Vector3d& place) const {
  return state_->geo->LonLat(place.x(), place.y());
}

void ComparisonChangesOptions::Check() const {
  candidates.Check();
  RIVAGE_CHECK(merge_distance_m >= 0, "ComparisonChangesOptions.merge_distance_m must be >= 0");
}

std::vector<changes::ChangeCandidate> ComputeComparisonChanges(
    project::Project& project, int64_t comparison, const ComparisonChangesOptions& options,
    Feedback* feedback) {
  options.Check();
  const ComparisonScene scene(project, comparison);
  const std::vector<project::PairRecord> pairs = project.Pairs(comparison);
  std::vector<changes::ChangeCandidate> all;
  for (size_t i = 0; i < pairs.size(); ++i) {
    if (feedback != nullptr) {
      feedback->ThrowIfCancelled();
      feedback->SetProgress(static_cast<double>(i) / pairs.size(),
                            StringPrintf("pair %zu of %zu", i + 1, pairs.size()));
    }
    const project::PairRecord& pair = pairs[i];
    const cv::Mat warped = ReadImage(project.CachePath(pair.warp));
    const cv::Mat consistency =
        pair.consistency.empty() ? cv::Mat()
                                 : ReadImage(project.CachePath(pair.consistency), ImageMode::kGray);
    const std::string mask_path = JoinPath(PairFolder(project, pair), compare::kPairMaskFile);
    const cv::Mat mask = options.use_shore_mask && FileExists(mask_path)
                             ? ReadImage(mask_path, ImageMode::kGray)
                             : cv::Mat();
    const Frame& frame = FrameOf(scene.a(), pair.a_seq);
    const cv::Mat original = ReadImage(scene.a().ImagePath(frame));
    const cv::Mat reference = original.size() == warped.size()
                                  ? original
                                  : flow::ResizeArea(original, warped.cols, warped.rows);
    const double sx = static_cast<double>(original.cols) / warped.cols;
    const double sy = static_cast<double>(original.rows) / warped.rows;
    for (changes::ChangeCandidate c : changes::SuggestChanges(
             reference, warped, consistency, mask.size() == warped.size() ? mask : cv::Mat(),
             options.candidates)) {
      c.pair = pair.index;
      c.bbox = cv::Rect(static_cast<int>(std::floor(c.bbox.x * sx)),
                        static_cast<int>(std::floor(c.bbox.y * sy)),
                        static_cast<int>(std::ceil(c.bbox.width * sx)),
                        static_cast<int>(std::ceil(c.bbox.height * sy)));
      const Eigen::Vector2d centre(c.bbox.x + c.bbox.width / 2.0, c.bbox.y + c.bbox.height / 2.0);
      c.place = scene.PlaceOf('a', pair.a_seq, centre);
      all.push_back(c);
    }
  }
  if (feedback != nullptr) feedback->SetProgress(1.0);
  return changes::RankCandidates(all, options.merge_distance_m, 0);
}

std::vector<changes::ChangeCandidate> SuggestComparisonChanges(
    project::Project& project, int64_t comparison, const ComparisonChangesOptions& options,
    Feedback* feedback) {
  labels::LabelStore store(&project);
  store.StoreCandidates(comparison,
                        ComputeComparisonChanges(project, comparison, options, feedback));
  return store.Candidates(comparison);
}

changes::Annotation PrepareAnnotation(project::Project& project, changes::Annotation a,
                                      const ComparisonScene* scene) {
  const auto pair = project.FindPair(a.comparison, a.pair);
  if (!pair) {
    throw Error(StringPrintf("%s: comparison %lld has no pair %d", project.path().c_str(),
                             static_cast<long long>(a.comparison), a.pair));
  }
  std::unique_ptr<ComparisonScene> own;
  if (scene == nullptr) {
    own = std::make_unique<ComparisonScene>(project, a.comparison);
    scene = own.get();
  }
  a.frame_seq = a.image == 'b' ? pair->b_seq : pair->a_seq;
  const Survey& survey = scene->survey(a.image);
  a.survey = survey.id;
  if (a.image_width <= 0 || a.image_height <= 0) {
    const cv::Size size = ReadImageSize(survey.ImagePath(FrameOf(survey, a.frame_seq)));
    a.image_width = size.width;
    a.image_height = size.height;
  }
  changes::ValidateAnnotation(a);
  const cv::Rect2d box = a.BoundingBox();
  a.place = scene->PlaceOf(a.image, a.frame_seq, {box.x + box.width / 2, box.y + box.height / 2});
  return a;
}

int64_t AnnotatePair(project::Project& project, changes::Annotation a,
                     const ComparisonScene* scene) {
  return labels::LabelStore(&project).AddAnnotation(PrepareAnnotation(project, a, scene));
}

changes::Annotation PrepareAcceptance(project::Project& project, int64_t comparison,
                                      int64_t candidate, changes::Annotation details,
                                      const ComparisonScene* scene) {
  labels::LabelStore store(&project);
  for (const changes::ChangeCandidate& c : store.Candidates(comparison)) {
    if (c.id != candidate) continue;
    details.comparison = comparison;
    details.pair = c.pair;
    details.image = c.image;
    details.candidate = c.id;
    const cv::Rect& r = c.bbox;
    details.polygon = {
        {r.x, r.y}, {r.x + r.width, r.y}, {r.x + r.width, r.y + r.height}, {r.x, r.y + r.height}};
    return PrepareAnnotation(project, details, scene);
  }
  throw Error(
      StringPrintf("%s: comparison %lld has no change candidate %lld (see rivage-cli "
                   "changes --json)",
                   project.path().c_str(), static_cast<long long>(comparison),
                   static_cast<long long>(candidate)));
}

int64_t AcceptCandidate(project::Project& project, int64_t comparison, int64_t candidate,
                        changes::Annotation details, const ComparisonScene* scene) {
  const changes::Annotation a = PrepareAcceptance(project, comparison, candidate, details, scene);
  // AddAnnotation marks its candidate accepted in the same transaction.
  return labels::LabelStore(&project).AddAnnotation(a);
}

ExportSummary ExportProject(project::Project& project, const std::string& out_dir,
                            Feedback* feedback, bool replace) {
  ExportSummary summary;
  labels::LabelStore store(&project);
  OutputFolder folder(out_dir, "export", replace);
  const std::vector<labels::Label> labels = store.Labels();
  const std::vector<labels::Label> latest = labels::LatestLabels(labels);
  std::map<std::pair<int64_t, int>, std::string> labelled;
  for (const labels::Label& l : latest) {
    if (l.kind == labels::LabelKind::kQuality) labelled[{l.comparison, l.pair}] = l.value;
  }

  ReportInput report;
  report.title = "Rivage: " + std::filesystem::path(project.path()).filename().string();
  std::vector<ExportPair> all_pairs;
  std::map<int64_t, std::unique_ptr<ComparisonScene>> scenes;
  std::vector<std::vector<Eigen::Vector2d>> trajectories;
  std::set<std::string> drawn;
  for (const project::ComparisonRecord& c : project.Comparisons()) {
    if (feedback != nullptr) feedback->ThrowIfCancelled();
    ReportComparison rc;
    rc.id = c.id;
    rc.a_survey = c.a;
    rc.b_survey = c.b;
    for (const project::PairRecord& p : project.Pairs(c.id)) {
      ExportPair e;
      e.comparison = c.id;
      e.index = p.index;
      e.a_survey = c.a;
      e.b_survey = c.b;
      e.a_seq = p.a_seq;
      e.b_seq = p.b_seq;
      e.auto_quality = project::QualityName(p.quality);
      const auto it = labelled.find({c.id, p.index});
      if (it != labelled.end()) e.labelled_quality = it->second;
      e.energy = p.energy;
      e.consistency = p.consistent_fraction;
      rc.auto_precise += p.quality == project::Quality::kPrecise;
      rc.auto_coarse += p.quality == project::Quality::kCoarse;
      rc.auto_misaligned += p.quality == project::Quality::kMisaligned;
      rc.pairs.push_back(e);
      all_pairs.push_back(e);
    }
    rc.labelled = labels::CountQualities(latest, c.id);
    report.comparisons.push_back(rc);
    ++summary.comparisons;
  }
  summary.pairs = static_cast<int>(all_pairs.size());
  WriteTextFile(Out(folder, "pairs.csv"), PairsCsv(all_pairs));
  labels::WriteLabelsCsv(Out(folder, "labels.csv"), labels);
  labels::WriteLabelsJson(Out(folder, "labels.json"), labels);
  summary.labels = static_cast<int>(labels.size());
  summary.files = 4;

  // Coarse-alignment truth per pair of surveys, in align-eval --truth's format.
  std::map<std::pair<std::string, std::string>, std::string> truth;
  for (const labels::Label& l : latest) {
    if (l.kind != labels::LabelKind::kCoarseTruth) continue;
    std::string& text = truth[{l.a_survey, l.b_survey}];
    if (text.empty()) text = "a_seq,b_seq,score,seconds\n";
    text += StringPrintf("%lld,%lld,0,%s\n", static_cast<long long>(l.a_seq),
                         static_cast<long long>(l.b_seq), labels::CsvNumber(l.seconds).c_str());
  }
  for (const auto& [key, text] : truth) {
    WriteTextFile(Out(folder, "coarse_truth_" + key.first + "_" + key.second + ".csv"), text);
    ++summary.files;
  }

  const std::vector<changes::Annotation> annotations = store.Annotations();
  std::vector<PlacedAnnotation> placed;
  std::vector<Eigen::Vector2d> places;
  for (size_t i = 0; i < annotations.size(); ++i) {
    if (feedback != nullptr) {
      feedback->ThrowIfCancelled();
      feedback->SetProgress(static_cast<double>(i) / annotations.size(), "changes");
    }
    const changes::Annotation& a = annotations[i];
    auto& scene = scenes[a.comparison];
    if (!scene) {
      scene = std::make_unique<ComparisonScene>(project, a.comparison);
      for (const Survey* s : {&scene->a(), &scene->b()}) {
        if (!drawn.insert(s->id).second) continue;
        std::vector<Eigen::Vector2d> line;
        for (const Frame& f : s->frames) line.emplace_back(f.x, f.y);
        trajectories.push_back(std::move(line));
      }
    }
    PlacedAnnotation p;
    p.annotation = a;
    if (a.place.allFinite()) p.lon_lat = scene->LonLat(a.place);
    const Survey& survey = scene->survey(a.image);
    const Frame& frame = FrameOf(survey, a.frame_seq);
    p.image_file = survey.ImagePath(frame);
    places.push_back(a.place.head<2>());

    // Crops of both dates at the change: the reference frame and the target warped onto it
    // (the same pixels show the same place); for a mark on the target, its own frame.
    ReportChange rc;
    rc.placed = p;
    const auto pair = project.FindPair(a.comparison, a.pair);
    const std::string dir = StringPrintf("changes/%lld/", static_cast<long long>(a.id));
    try {
      const cv::Mat image = ReadImage(p.image_file);
      cv::Mat other;
      if (pair && a.image == 'a') {
        other = ReadImage(project.CachePath(pair->warp));
        if (other.size() != image.size()) other = flow::ResizeArea(other, image.cols, image.rows);
      } else if (pair) {
        other = ReadImage(scene->a().ImagePath(FrameOf(scene->a(), pair->a_seq)));
        if (other.size() != image.size()) other = flow::ResizeArea(other, image.cols, image.rows);
      }
      const cv::Rect2d box = a.BoundingBox();
      const cv::Mat crop = CropAround(image, box);
      const cv::Mat crop_other = other.empty() ? cv::Mat() : CropAround(other, box);
      const cv::Mat& crop_a = a.image == 'a' ? crop : crop_other;
      const cv::Mat& crop_b = a.image == 'a' ? crop_other : crop;
      if (!crop_a.empty()) WriteImage(rc.crop_a = Out(folder, dir + "a.png"), crop_a);
      if (!crop_b.empty()) WriteImage(rc.crop_b = Out(folder, dir + "b.png"), crop_b);
      if (!crop_a.empty() && !crop_b.empty()) {
        flow::WriteFlickerGif(rc.flicker_gif = Out(folder, dir + "flicker.gif"), {crop_a, crop_b},
                              50);
      }
      summary.files += 3;
    } catch (const Error& e) {
      // The change is exported without pictures, and the report says why.
      rc.placed.annotation.note += std::string(rc.placed.annotation.note.empty() ? "" : " ") +
                                   "[no pictures: " + e.what() + "]";
    }
    report.changes.push_back(rc);
    placed.push_back(p);
  }
  summary.annotations = static_cast<int>(placed.size());
  WriteTextFile(Out(folder, "changes.geojson"), ChangesGeoJson(placed));
  WriteTextFile(Out(folder, "changes_coco.json"), ChangesCoco(placed));
  report.map_png = Out(folder, "map.png");
  WriteImage(report.map_png, DrawChangeMap(trajectories, places));
  WriteTextFile(Out(folder, "report.html"), ReportHtml(report));
  summary.files += 4;
  folder.Commit();
  if (feedback != nullptr) feedback->SetProgress(1.0);
  return summary;
}

}  // namespace rivage::exports
