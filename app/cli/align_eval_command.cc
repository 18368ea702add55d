// rivage-cli align-eval: every alignment method against a reference (paper §5.4, Figs. 9-12).
#include <cmath>
#include <cstdio>
#include <map>

#include "app/cli/align_common.h"
#include "app/cli/align_plots.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "core/align/align_eval.h"
#include "core/sim/truth_io.h"
#include "core/survey/survey_loader.h"
#include "core/survey/survey_set.h"
#include "core/util/file.h"
#include "core/util/json_writer.h"
#include "core/util/text.h"

namespace rivage::cli {
namespace {

using align::AlignMethod;

std::vector<AlignMethod> ParseMethods(const std::string& list, bool have_model) {
  std::vector<AlignMethod> out;
  std::string text = list;
  if (text.empty())
    text = have_model ? "gps,slam,orb,siftflow,seqslam,cnn" : "gps,slam,orb,siftflow,seqslam";
  std::vector<std::string_view> fields;
  SplitFields(text, ',', &fields);
  for (std::string_view f : fields) {
    const auto m = align::ParseAlignMethod(f);
    if (!m)
      throw Error("--methods: unknown method '" + std::string(f) +
                  "' (gps, slam, orb, siftflow, seqslam, cnn)");
    out.push_back(*m);
  }
  return out;
}

// One survey pair: every method scored against the reference.
struct PairEval {
  std::string reference_kind;  // "labels FILE", "simulator truth", "slam"
  std::vector<std::string> methods;
  std::vector<align::AlignResult> results;
  std::vector<std::vector<align::FrameOffset>> offsets;
  std::vector<align::MethodScore> scores;
  std::map<std::string, std::string> failures;  // method -> message
};

PairEval EvaluatePair(const Survey& a, const Survey& b, const std::vector<AlignMethod>& methods,
                      align::AlignOptions options, const std::string& truth_file,
                      Feedback* feedback) {
  PairEval e;
  align::Reference reference;
  if (!truth_file.empty()) {
    reference = align::ReadReferenceLabels(truth_file, a, b);
    e.reference_kind = "labels " + truth_file;
  } else if (HasSurveyTruth(a.root) && HasSurveyTruth(b.root)) {
    reference = align::SimulatedTruthReference(a.root, b.root);
    e.reference_kind = "simulator truth";
  } else {
    options.method = AlignMethod::kSlam;
    reference = align::ReferenceFromAlignment(align::AlignSurveys(a, b, options, feedback));
    e.reference_kind = "slam";
  }
  for (size_t k = 0; k < methods.size(); ++k) {
    options.method = methods[k];
    const std::string name = align::AlignMethodName(methods[k]);
    Feedback sub(feedback, double(k) / methods.size(), double(k + 1) / methods.size());
    if (feedback && feedback->IsCancelled()) throw Cancelled();
    try {
      align::AlignResult r = align::AlignSurveysDetailed(a, b, options, &sub);
      e.offsets.push_back(align::CompareWithReference(r.alignment, reference, a, b));
      e.scores.push_back(align::Summarise(e.offsets.back(), options.step_s));
      e.methods.push_back(name);
      e.results.push_back(std::move(r));
    } catch (const Cancelled&) {
      throw;
    } catch (const Error& err) {
      e.failures[name] = err.what();
      std::fprintf(stderr, "align-eval: %s on %s/%s: %s\n", name.c_str(), a.id.c_str(),
                   b.id.c_str(), err.what());
    }
  }
  return e;
}

void WriteMethodsJson(JsonWriter* j, const PairEval& e) {
  j->Key("methods").BeginObject();
  for (size_t k = 0; k < e.methods.size(); ++k) {
    const align::MethodScore& s = e.scores[k];
    j->Key(e.methods[k]).BeginObject();
    j->Field("frames", s.frames).Field("median_abs_offset_s", s.median_abs_offset_s);
    j->Field("mean_abs_offset_s", s.mean_abs_offset_s).Field("within_step", s.within_step);
    j->Field("matched", static_cast<int64_t>(e.results[k].alignment.matches.size()));
    j->Field("pairs_scored", e.results[k].stats.pairs_scored);
    j->Field("time_s", e.results[k].stats.time_s);
    j->EndObject();
  }
  j->EndObject();
  j->Key("failed").BeginObject();
  for (const auto& [name, message] : e.failures) j->Field(name, message);
  j->EndObject();
}

int RunPair(const ArgParser& args, const align::AlignOptions& options, Feedback* feedback) {
  const std::string a_dir = args.positional()[0], b_dir = args.positional()[1];
  ImportReport ra, rb;
  const Survey a = LoadSurvey(a_dir, &ra), b = LoadSurvey(b_dir, &rb);
  const PairEval e =
      EvaluatePair(a, b, ParseMethods(args.Get("methods"), !options.cnn_model.empty()), options,
                   args.Get("truth"), feedback);
  if (e.methods.empty()) throw Error("no method could align " + a.id + " and " + b.id);
  WriteFolderWhole(args.Get("out"), [&](const std::string& dir) {
    std::string csv = "method,a_seq,a_t,b_seq,reference_b_seq,offset_s\n";
    std::vector<OffsetSeries> series;
    for (size_t k = 0; k < e.methods.size(); ++k) {
      OffsetSeries s{e.methods[k], {}, {}};
      for (const align::FrameOffset& o : e.offsets[k]) {
        csv += StringPrintf("%s,%lld,%.3f,%lld,%lld,%.3f\n", e.methods[k].c_str(),
                            static_cast<long long>(o.a_seq), o.a_t, static_cast<long long>(o.b_seq),
                            static_cast<long long>(o.reference_b_seq), o.offset_s);
        s.a_t.push_back(o.a_t);
        s.offset_s.push_back(o.offset_s);
      }
      series.push_back(std::move(s));
      align::AlignOptions o = options;
      o.method = *align::ParseAlignMethod(e.methods[k]);
      WriteAlignOutputs(JoinPath(dir, e.methods[k]), e.results[k], o, a_dir, b_dir);
    }
    WriteTextFile(JoinPath(dir, "eval.csv"), csv);
    JsonWriter j;
    j.BeginObject().Field("a", a.id).Field("b", b.id).Field("reference", e.reference_kind);
    j.Field("step_s", options.step_s);
    WriteMethodsJson(&j, e);
    j.EndObject();
    WriteTextFile(JoinPath(dir, "report.json"), j.str() + "\n");
    WriteOffsetPlots(dir, series, a.id + " / " + b.id + " against the " + e.reference_kind);
  });
  std::printf("%s / %s against the %s:\n", a.id.c_str(), b.id.c_str(), e.reference_kind.c_str());
  std::printf("  %-9s %6s %10s %10s %8s\n", "method", "frames", "median_s", "mean_s", "within");
  for (size_t k = 0; k < e.methods.size(); ++k) {
    std::printf("  %-9s %6d %10.2f %10.2f %8.3f\n", e.methods[k].c_str(), e.scores[k].frames,
                e.scores[k].median_abs_offset_s, e.scores[k].mean_abs_offset_s,
                e.scores[k].within_step);
  }
  return e.failures.empty() ? kExitOk : kExitInputProblems;
}

int RunProject(const ArgParser& args, const align::AlignOptions& options, Feedback* feedback) {
  const SurveySet set = LoadSurveySet(args.Get("project-dir"));
  const std::string ref_id = args.Get("reference");
  const Survey* ref = nullptr;
  for (const Survey& s : set.surveys)
    if (s.id == ref_id) ref = &s;
  if (!ref) throw Error(args.Get("project-dir") + ": no survey " + ref_id + " (--reference)");
  if (!ref->date) throw Error("survey " + ref_id + ": no date (weeks apart need one)");
  const std::vector<AlignMethod> methods =
      ParseMethods(args.Get("methods"), !options.cnn_model.empty());
  std::string csv =
      "reference,survey,weeks,method,frames,median_abs_offset_s,mean_abs_offset_s,within_step,"
      "reference_kind\n";
  std::string md = "| survey | weeks |";
  for (AlignMethod m : methods) md += std::string(" ") + align::AlignMethodName(m) + " |";
  md += "\n| --- | --- |";
  for (size_t k = 0; k < methods.size(); ++k) md += " --- |";
  md += "\n";
  std::map<std::string, WeeksSeries> weeks;
  int failures = 0, done = 0, others = static_cast<int>(set.surveys.size()) - 1;
  for (const Survey& s : set.surveys) {
    if (&s == ref) continue;
    Feedback sub(feedback, double(done) / others, double(done + 1) / others);
    const double w =
        s.date ? std::fabs(s.date->DaysSinceEpoch() - ref->date->DaysSinceEpoch()) / 7.0 : NAN;
    PairEval e;
    try {
      e = EvaluatePair(*ref, s, methods, options, "", &sub);
    } catch (const Cancelled&) {
      throw;
    } catch (const Error& err) {
      std::fprintf(stderr, "align-eval: %s / %s: %s\n", ref_id.c_str(), s.id.c_str(), err.what());
      ++failures;
      ++done;
      continue;
    }
    failures += static_cast<int>(e.failures.size());
    md += StringPrintf("| %s | %.1f |", s.id.c_str(), w);
    for (AlignMethod m : methods) {
      const std::string name = align::AlignMethodName(m);
      size_t k = 0;
      while (k < e.methods.size() && e.methods[k] != name) ++k;
      if (k == e.methods.size()) {
        md += " failed |";
        continue;
      }
      const align::MethodScore& sc = e.scores[k];
      csv += StringPrintf("%s,%s,%.2f,%s,%d,%.3f,%.3f,%.4f,%s\n", ref_id.c_str(), s.id.c_str(), w,
                          name.c_str(), sc.frames, sc.median_abs_offset_s, sc.mean_abs_offset_s,
                          sc.within_step, e.reference_kind.c_str());
      md += StringPrintf(" %.1f s / %.0f %% |", sc.median_abs_offset_s, 100.0 * sc.within_step);
      WeeksSeries& series = weeks[name];
      series.method = name;
      series.weeks.push_back(w);
      series.values.push_back(sc.median_abs_offset_s);
    }
    md += "\n";
    ++done;
  }
  md += StringPrintf(
      "\nEach cell: median |offset| from the reference, and the share of frames within "
      "one step (%g s).\n",
      options.step_s);
  WriteFolderWhole(args.Get("out"), [&](const std::string& dir) {
    WriteTextFile(JoinPath(dir, "table.csv"), csv);
    WriteTextFile(JoinPath(dir, "table.md"), md);
    std::vector<WeeksSeries> series;
    for (auto& [name, s] : weeks) series.push_back(s);
    WriteWeeksPlot(dir, series, "aligned with " + ref_id + ": accuracy against weeks apart");
  });
  std::printf("%s", md.c_str());
  return failures ? kExitInputProblems : kExitOk;
}

}  // namespace

int RunAlignEval(int argc, char** argv) {
  ArgParser args(
      "align-eval SURVEY_A SURVEY_B --out DIR | align-eval --project-dir DIR --reference YYMMDD "
      "--out DIR",
      "Runs the alignment methods and scores each against a reference: --truth labels "
      "(a_seq,b_seq CSV or OpenSeqSLAM2's ground-truth matrix), else the simulator's truth "
      "(truth/poses.csv), else the slam method (paper Fig. 12). A pair: DIR/eval.csv (offset per "
      "frame and method), DIR/report.json, Fig. 9's plots (offsets, distribution; PNG and SVG) "
      "and each method's outputs in DIR/METHOD/. A project: the reference aligned with every "
      "other survey, DIR/table.md and table.csv (accuracy per method against weeks apart) and "
      "DIR/weeks.png/.svg.");
  args.AddPositional("SURVEY_A", "the reference survey", false);
  args.AddPositional("SURVEY_B", "the survey aligned onto it", false);
  args.AddOption("out", "DIR", "output folder (created whole)");
  args.AddOption("methods", "LIST", "comma-separated methods (default: all; cnn with --model)");
  args.AddOption("truth", "FILE", "labels: a_seq,b_seq CSV or OpenSeqSLAM2 ground truth");
  args.AddOption("project-dir", "DIR", "a folder of surveys: align --reference with each other");
  args.AddOption("reference", "YYMMDD", "the survey the others are aligned with (--project-dir)");
  AddAlignOptions(&args);
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  const bool project = args.Has("project-dir");
  if (!args.Has("out") || args.Get("out").empty() ||
      (project ? !args.Has("reference") || !args.positional().empty()
               : args.positional().size() != 2)) {
    std::fprintf(stderr,
                 "rivage-cli align-eval: give SURVEY_A SURVEY_B --out DIR, or "
                 "--project-dir DIR --reference YYMMDD --out DIR\n%s",
                 args.Usage().c_str());
    return kExitUsage;
  }
  align::AlignOptions options = AlignOptionsFrom(args);
  options.Check();
  Feedback feedback;
  InterruptGuard interrupt([&feedback] { feedback.Cancel(); });
  const int code =
      project ? RunProject(args, options, &feedback) : RunPair(args, options, &feedback);
  return code;
}

}  // namespace rivage::cli
