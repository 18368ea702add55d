#include "core/compare/compare_surveys.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "core/align/align_surveys.h"
#include "core/compare/pair_files.h"
#include "core/engine/engine.h"
#include "core/project/project.h"
#include "core/slam/slam_result_reader.h"
#include "core/survey/survey_loader.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "core/util/file.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage::compare {
namespace {

// FNV-1a, 64 bits, as 16 hex digits: a stable digest (std::hash is not stable across builds).
std::string Digest(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return StringPrintf("%016llx", static_cast<unsigned long long>(h));
}

std::string G(double v) { return StringPrintf("%.17g,", v); }

std::string RegistrationText(const PairRegistrationOptions& o) {
  std::string s = "offsets:";
  for (double t : o.local_search.offsets_s) s += G(t);
  s += "search:" + o.local_search.flow.ModelKey() + "flow:" + o.flow.ModelKey();
  s += "mask:" + G(o.use_mask) + G(o.mask.disc_radius_px) + G(o.mask.landmarks.water_below_z) +
       G(o.mask.landmarks.sky_distance_m) + G(o.mask.landmarks.sky_above_z) + G(o.max_time_gap_s);
  s += "quality:" + G(o.quality.precise_min_consistency) + G(o.quality.precise_max_energy) +
       G(o.quality.misaligned_max_consistency);
  return s;
}

// Rough seconds per task kind on two cores: weights of the overall progress.
constexpr double kSlamWeight = 30.0, kAlignWeight = 3.0, kViewSetWeight = 0.5, kPairWeight = 1.5;
// Pairs assumed before the view set says how many there are.
constexpr int kGuessedPairs = 20;

// Follows the engine's tasks of one comparison for the overall progress.
class ProgressTracker {
 public:
  ProgressTracker(engine::Engine& engine, Feedback* feedback)
      : engine_(engine), feedback_(feedback) {
    handle_ = engine_.AddObserver([this](const engine::TaskStatus& s) {
      std::lock_guard<std::mutex> lock(mutex_);
      progress_[s.id] = s.finished() ? 1.0 : s.progress;
    });
  }
  ~ProgressTracker() { engine_.RemoveObserver(handle_); }

  engine::task_t Add(engine::TaskSpec spec, double weight) {
    // Not under mutex_: the engine calls the observer from Add.
    const engine::task_t id = engine_.Add(std::move(spec));
    std::lock_guard<std::mutex> lock(mutex_);
    weights_[id] = weight;
    return id;
  }
  void set_pending_weight(double w) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_weight_ = w;
  }

  // Waits for the tasks, reporting progress and passing a cancel of the feedback on to them;
  // then rethrows as Engine::Wait for the first that did not end done.
  void Wait(const std::vector<engine::task_t>& ids, const std::string& message) {
    for (;;) {
      if (feedback_ != nullptr && feedback_->IsCancelled()) {
        for (engine::task_t id : ids) engine_.Cancel(id);
      }
      const bool all = std::all_of(
          ids.begin(), ids.end(), [&](engine::task_t id) { return engine_.Status(id).finished(); });
      Report(message);
      if (all) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

 private:
  void Report(const std::string& message) {
    if (feedback_ == nullptr) return;
    double done = 0, total = pending_weight_;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [id, w] : weights_) {
        const auto p = progress_.find(id);
        done += w * (p == progress_.end() ? 0.0 : p->second);
        total += w;
      }
    }
    feedback_->SetProgress(total > 0 ? done / total : 0.0, message);
  }

  engine::Engine& engine_;
  Feedback* feedback_;
  int handle_ = 0;
  std::mutex mutex_;
  std::map<engine::task_t, double> weights_;   // this comparison's tasks
  std::map<engine::task_t, double> progress_;  // every task the engine reported
  double pending_weight_ = 0.0;
};

std::optional<slam::SlamMap> ReadSlamIfAny(const Survey& survey) {
  const std::string dir = slam::SlamDirOf(survey.root);
  if (!slam::HasSlamMap(dir)) return std::nullopt;
  return slam::ReadSlamMap(dir);
}

// Marks the comparison as `status` (a failure's message in error), keeping what is stored.
void Finish(project::Project& project, int64_t id, project::ComparisonStatus status,
            const std::string& error, double time_s) {
  std::optional<project::ComparisonRecord> c = project.FindComparison(id);
  if (!c) return;
  c->status = status;
  c->error = error;
  c->time_s = time_s;
  project.UpdateComparison(*c);
}

}  // namespace

void CompareOptions::Check() const {
  align.Check();
  viewset.Check();
  registration.Check();
  RIVAGE_CHECK(jobs >= 0, "compare: jobs must be >= 0");
}

std::string AlignmentKey(const align::AlignOptions& o) {
  return Digest(std::string(align::AlignMethodName(o.method)) + G(o.step_s) + G(o.window_m) +
                G(o.window_deg) + G(o.pose_max_distance_m) + G(o.pose_b_step_s) +
                G(o.slam_shore_weight) + G(o.path.max_step) + G(o.path.min_length) +
                G(o.path.gap_quantile) + o.FeatureKey());
}

std::string ViewSetKey(int64_t alignment, const cover::ViewSetOptions& o) {
  return Digest(G(static_cast<double>(alignment)) + G(o.shore_distance_m) + G(o.shore_thickness_m) +
                G(o.cell_size_m) + G(o.min_landmarks_per_cell) + G(o.shore_line_max_gap_m) +
                G(o.max_yaw_rate) + G(o.max_position_distance_m) + G(o.max_axis_distance_m) +
                G(o.use_slam_poses));
}

std::string ComparisonKey(const CompareOptions& o) {
  return Digest(AlignmentKey(o.align) + ViewSetKey(0, o.viewset) +
                RegistrationText(o.registration));
}

std::string PairKey(const std::string& comparison_key, seq_t a_seq, seq_t b_seq) {
  return Digest(comparison_key + StringPrintf(":%lld:%lld", static_cast<long long>(a_seq),
                                              static_cast<long long>(b_seq)));
}

CompareSummary CompareSurveys(project::Project& project, engine::Engine& engine,
                              const std::string& a, const std::string& b,
                              const CompareOptions& options, Feedback* feedback) {
  options.Check();
  Timer timer;
  RIVAGE_CHECK(a != b, "compare: survey " + a + " compared with itself");
  std::optional<project::SurveyRecord> ra = project.FindSurvey(a), rb = project.FindSurvey(b);
  for (const auto& [id, r] : {std::make_pair(a, &ra), std::make_pair(b, &rb)}) {
    RIVAGE_CHECK(r->has_value(), project.path() + ": no survey " + id +
                                     " in the project (rivage-cli project create/add)");
  }
  ImportReport report_a, report_b;
  const Survey sa = LoadSurvey(ra->root, &report_a);
  const Survey sb = LoadSurvey(rb->root, &report_b);
  ProgressTracker tracker(engine, feedback);
  tracker.set_pending_weight(kAlignWeight + kViewSetWeight + kGuessedPairs * kPairWeight);

  // SLAM where missing (surveys without images cannot have it).
  std::vector<std::string> notes;
  std::mutex notes_mutex;
  std::vector<engine::task_t> slam_tasks;
  for (const Survey* s : {&sa, &sb}) {
    if (s->CountImages() == 0 || slam::HasSlamMap(slam::SlamDirOf(s->root)) ||
        !options.align.run_slam)
      continue;
    engine::TaskSpec spec;
    spec.name = "slam " + s->id;
    spec.run = [&, s](Feedback& fb) {
      try {
        options.align.run_slam(s->root, &fb);
      } catch (const Cancelled&) {
        throw;
      } catch (const Error& e) {
        // The comparison goes on by GPS rather than stopping: said in the summary.
        std::lock_guard<std::mutex> lock(notes_mutex);
        notes.push_back("SLAM of " + s->id + " failed (" + e.what() + ")");
      }
    };
    slam_tasks.push_back(tracker.Add(std::move(spec), kSlamWeight));
  }
  tracker.Wait(slam_tasks, "SLAM");
  for (engine::task_t id : slam_tasks) engine.Wait(id);
  const std::optional<slam::SlamMap> slam_a = ReadSlamIfAny(sa), slam_b = ReadSlamIfAny(sb);

  CompareSummary summary;
  summary.a = a;
  summary.b = b;
  align::AlignOptions align_options = options.align;
  if (align_options.method == align::AlignMethod::kSlam && (!slam_a || !slam_b))
    align_options.method = align::AlignMethod::kGps;  // no images, or SLAM failed
  summary.method = align::AlignMethodName(align_options.method);

  // Coarse alignment, stored once per (a, b, method, options); its cost matrix and path go to
  // the cache (AlignmentFilesDir) for the workstation's matrix panel.
  align::Alignment alignment;
  int64_t alignment_id = 0;
  const std::string alignment_key = AlignmentKey(align_options);
  const auto align_task = [&](const std::string& name, bool store) {
    engine::TaskSpec spec;
    spec.name = name;
    spec.run = [&, store](Feedback& fb) {
      Timer t;
      const align::AlignResult result = align::AlignSurveysDetailed(sa, sb, align_options, &fb);
      if (store) {
        alignment = result.alignment;
        project::AlignmentRecord record;
        record.a = a;
        record.b = b;
        record.method = summary.method;
        record.options_key = alignment_key;
        record.matches = alignment.matches;
        record.time_s = t.ElapsedSeconds();
        alignment_id = project.StoreAlignment(record);
      }
      WriteAlignmentFiles(project.CachePath(AlignmentFilesDir(alignment_id)), result.matrix,
                          result.path);
    };
    const engine::task_t id = tracker.Add(std::move(spec), kAlignWeight);
    tracker.Wait({id}, "coarse alignment");
    engine.Wait(id);
  };
  const std::string align_name = "align " + a + " " + b + " (" + summary.method + ")";
  if (const auto stored = project.FindAlignment(a, b, summary.method, alignment_key)) {
    alignment_id = stored->id;
    alignment.method = stored->method;
    alignment.a_id = a;
    alignment.b_id = b;
    alignment.matches = stored->matches;
    // Stored before the matrix was kept: the pose methods redo it in under a second (the
    // stored matches stay); the appearance ones would take minutes, their panel shows the path.
    const bool pose = align_options.method == align::AlignMethod::kGps ||
                      align_options.method == align::AlignMethod::kSlam;
    if (pose && !FileExists(project.CachePath(AlignmentFilesDir(alignment_id) + "/" +
                                              kAlignmentMatrixFile)))
      align_task(align_name + " cost matrix", /*store=*/false);
  } else {
    align_task(align_name, /*store=*/true);
  }

  // The minimum view set of that alignment.
  std::vector<project::ViewPair> view_pairs;
  const std::string viewset_key = ViewSetKey(alignment_id, options.viewset);
  int64_t viewset_id = 0;
  if (const auto stored = project.FindViewSet(a, b, viewset_key)) {
    viewset_id = stored->id;
    view_pairs = stored->pairs;
    summary.coverage = stored->coverage;
  } else {
    engine::TaskSpec spec;
    spec.name = "view set " + a + " " + b;
    spec.run = [&](Feedback& fb) {
      const cover::ViewSet vs =
          cover::SelectViewSet(sa, slam_a ? &*slam_a : nullptr, sb, slam_b ? &*slam_b : nullptr,
                               alignment, options.viewset, &fb);
      project::ViewSetRecord record;
      record.alignment = alignment_id;
      record.a = a;
      record.b = b;
      record.options_key = viewset_key;
      record.candidates = vs.candidates;
      record.coverage = vs.coverage;
      record.time_s = vs.time_s;
      for (const cover::ViewPair& p : vs.pairs) record.pairs.push_back({p.a_seq, p.b_seq});
      view_pairs = record.pairs;
      summary.coverage = vs.coverage;
      viewset_id = project.StoreViewSet(record);
    };
    const engine::task_t id = tracker.Add(std::move(spec), kViewSetWeight);
    tracker.Wait({id}, "view set");
    engine.Wait(id);
  }
  summary.candidates = static_cast<int>(alignment.matches.size());
  summary.selected = static_cast<int>(view_pairs.size());

  const std::string comparison_key = ComparisonKey(options);
  project::ComparisonRecord comparison =
      project.FindOrCreateComparison(a, b, summary.method, comparison_key);
  summary.comparison = comparison.id;
  comparison.status = project::ComparisonStatus::kRunning;
  comparison.alignment = alignment_id;
  comparison.viewset = viewset_id;
  comparison.candidates = summary.candidates;
  comparison.selected = summary.selected;
  comparison.coverage = summary.coverage;
  comparison.error.clear();
  project.UpdateComparison(comparison);

  // One task per pair, skipped when stored with the same key.
  PairRegistrationOptions registration = options.registration;
  const int jobs = options.jobs > 0 ? options.jobs : engine.threads();
  if (jobs > 1) {
    registration.flow.num_threads = 1;
    registration.local_search.flow.num_threads = 1;
  }
  const PairRegistrationSurvey side_a{&sa, slam_a ? &*slam_a : nullptr};
  const PairRegistrationSurvey side_b{&sb, slam_b ? &*slam_b : nullptr};
  tracker.set_pending_weight(0);
  std::vector<engine::task_t> pair_tasks;
  for (int k = 0; k < summary.selected; ++k) {
    const project::ViewPair vp = view_pairs[k];
    engine::TaskSpec spec;
    spec.name = StringPrintf("register pair %d of comparison %lld", k,
                             static_cast<long long>(comparison.id));
    spec.key = PairKey(comparison_key, vp.a_seq, vp.b_seq);
    spec.is_done = [&project, id = comparison.id, k, key = spec.key] {
      return project.HasPair(id, k, key);
    };
    spec.run = [&, k, vp, key = spec.key](Feedback& fb) {
      const RegisteredPair p = RegisterPair(side_a, side_b, vp.a_seq, vp.b_seq, registration, &fb);
      const std::string rel =
          StringPrintf("comparisons/%lld/%d", static_cast<long long>(comparison.id), k);
      WritePairFiles(project.CachePath(rel), p);
      project::PairRecord record;
      record.comparison = comparison.id;
      record.index = k;
      record.a_seq = p.a_seq;
      record.b_seq = p.b_seq;
      record.flow = rel + "/" + kPairFlowFile;
      record.warp = rel + "/" + kPairWarpedFile;
      record.consistency = rel + "/" + kPairConsistencyFile;
      record.energy = p.normalized_energy;
      record.consistent_fraction = p.consistency;
      record.quality = p.quality;
      record.key = key;
      record.time_s = p.seconds;
      project.StorePair(record);
    };
    pair_tasks.push_back(tracker.Add(std::move(spec), kPairWeight));
  }
  tracker.Wait(pair_tasks, "registration");
  bool cancelled = false;
  for (size_t k = 0; k < pair_tasks.size(); ++k) {
    const engine::TaskStatus s = engine.Status(pair_tasks[k]);
    if (s.state == engine::TaskState::kCancelled) cancelled = true;
    if (s.state == engine::TaskState::kDone && s.skipped) ++summary.reused;
    if (s.state == engine::TaskState::kFailed) {
      summary.failures.push_back(
          StringPrintf("pair %d (a_seq %lld, b_seq %lld): %s", static_cast<int>(k),
                       static_cast<long long>(view_pairs[k].a_seq),
                       static_cast<long long>(view_pairs[k].b_seq), s.error.c_str()));
    }
  }
  summary.time_s = timer.ElapsedSeconds();
  if (cancelled || (feedback != nullptr && feedback->IsCancelled())) {
    Finish(project, comparison.id, project::ComparisonStatus::kCancelled, "", summary.time_s);
    throw Cancelled();
  }
  for (const std::string& n : notes) summary.failures.insert(summary.failures.begin(), n);
  summary.registered = static_cast<int>(project.Pairs(comparison.id).size());
  summary.quality = project.CountQuality(comparison.id);
  comparison = *project.FindComparison(comparison.id);
  comparison.status = project::ComparisonStatus::kDone;
  comparison.registered = summary.registered;
  comparison.reused = summary.reused;
  comparison.time_s = summary.time_s;
  project.UpdateComparison(comparison);
  if (feedback != nullptr) feedback->SetProgress(1.0, "done");
  return summary;
}

std::vector<std::pair<std::string, std::string>> ConsecutiveSurveyPairs(project::Project& project) {
  const std::vector<project::SurveyRecord> surveys = project.Surveys();  // by date
  std::vector<std::pair<std::string, std::string>> pairs;
  for (size_t i = 0; i + 1 < surveys.size(); ++i)
    pairs.emplace_back(surveys[i].id, surveys[i + 1].id);
  return pairs;
}

std::vector<std::pair<std::string, std::string>> AllSurveyPairs(project::Project& project) {
  const std::vector<project::SurveyRecord> surveys = project.Surveys();
  std::vector<std::pair<std::string, std::string>> pairs;
  for (size_t i = 0; i < surveys.size(); ++i) {
    for (size_t j = i + 1; j < surveys.size(); ++j)
      pairs.emplace_back(surveys[i].id, surveys[j].id);
  }
  return pairs;
}

}  // namespace rivage::compare
