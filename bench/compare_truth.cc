// compare_truth: scores the stored comparisons of a project of simulated surveys against the
// simulator's truth (docs/compare.md, "How good"): per pair the truth class from the true
// correspondence (core/compare/quality.h, TruthQualityOf), per comparison the shares by truth
// and how often the automatic guess agrees, and the confusion matrix over all pairs. --plot
// draws the shares by truth against weeks apart (Figs. 16–17) with the workstation's quality
// plot, as PNG, SVG or PDF by the suffix.
//
//   compare_truth P.rivage [--plot FILE] [COMPARISON_ID...]     (default: every comparison)
#include <QApplication>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "core/compare/quality.h"
#include "core/flow/flo_io.h"
#include "core/project/project.h"
#include "core/sim/truth_flow.h"
#include "core/survey/survey.h"
#include "core/util/error.h"
#include "widgets/plots/plot_export.h"
#include "widgets/plots/quality_plot.h"

namespace {

namespace compare = rivage::compare;
namespace project = rivage::project;
namespace sim = rivage::sim;

long DaysApart(const project::SurveyRecord& a, const project::SurveyRecord& b) {
  const auto da = rivage::DateFromSurveyId(a.id), db = rivage::DateFromSurveyId(b.id);
  return da && db ? db->DaysSinceEpoch() - da->DaysSinceEpoch() : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string plot_file;
  std::vector<std::string> ids;
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "--plot" && i + 1 < argc)
      plot_file = argv[++i];
    else
      ids.push_back(argv[i]);
  }
  if (argc < 2) {
    std::fprintf(stderr, "usage: compare_truth P.rivage [--plot FILE] [COMPARISON_ID...]\n");
    return 2;
  }
  try {
    project::Project p = project::Project::Open(argv[1], project::OpenMode::kReadOnly);
    std::vector<project::ComparisonRecord> comparisons;
    std::vector<rivage::ComparisonQuality> shares;  // by truth, for --plot
    if (!ids.empty()) {
      for (const std::string& id : ids) {
        const auto c = p.FindComparison(std::atoll(id.c_str()));
        if (!c) throw rivage::Error("no comparison " + id + " in " + argv[1]);
        comparisons.push_back(*c);
      }
    } else {
      comparisons = p.Comparisons();
    }
    int confusion[3][3] = {};
    std::printf(
        "| comparison | surveys | days apart | pairs | precise | coarse | misaligned "
        "(truth) | guess agrees |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (const project::ComparisonRecord& c : comparisons) {
      const auto ra = p.FindSurvey(c.a), rb = p.FindSurvey(c.b);
      if (!ra || !rb) continue;
      const sim::SimulatedSurvey ta = sim::LoadSimulatedSurvey(ra->root);
      const sim::SimulatedSurvey tb = sim::LoadSimulatedSurvey(rb->root);
      const sim::World world(ta.world_options);
      int counts[3] = {}, agree = 0, n = 0;
      for (const project::PairRecord& pair : p.Pairs(c.id)) {
        const int ia = ta.truth.FindSeq(pair.a_seq), ib = tb.truth.FindSeq(pair.b_seq);
        if (ia < 0 || ib < 0) continue;
        const cv::Mat truth = sim::TrueCorrespondence(
            world, ta.camera, ta.appearance, ta.truth.poses[ia].world_from_camera, tb.appearance,
            tb.truth.poses[ib].world_from_camera, 2);
        const cv::Mat flow = rivage::flow::ReadFlo(p.CachePath(pair.flow));
        const int t = static_cast<int>(compare::TruthQualityOf(flow, truth).quality);
        const int g = static_cast<int>(pair.quality);
        ++counts[t];
        ++confusion[t][g];
        agree += t == g;
        ++n;
      }
      if (n == 0) continue;
      shares.push_back({QString::fromStdString(c.a + " → " + c.b),
                        std::abs(DaysApart(*ra, *rb)) / 7.0, counts[0], counts[1], counts[2]});
      std::printf("| %lld | %s → %s | %ld | %d | %.0f %% | %.0f %% | %.0f %% | %.0f %% |\n",
                  static_cast<long long>(c.id), c.a.c_str(), c.b.c_str(), DaysApart(*ra, *rb), n,
                  100.0 * counts[0] / n, 100.0 * counts[1] / n, 100.0 * counts[2] / n,
                  100.0 * agree / n);
    }
    std::printf(
        "\n| truth \\ guess | precise | coarse | misaligned |\n| --- | --- | --- | --- |\n");
    for (int t = 0; t < 3; ++t) {
      std::printf("| %s | %d | %d | %d |\n", project::QualityName(static_cast<project::Quality>(t)),
                  confusion[t][0], confusion[t][1], confusion[t][2]);
    }
    if (!plot_file.empty()) {
      // QCustomPlot draws through a QApplication; the offscreen platform needs no display.
      setenv("QT_QPA_PLATFORM", "offscreen", 0);
      QApplication app(argc, argv);
      rivage::QualityPlot plot;
      plot.resize(720, 420);
      plot.setComparisons(shares);
      const QString error = rivage::ExportPlot(plot.plot(), QString::fromStdString(plot_file));
      if (!error.isEmpty()) throw rivage::Error(error.toStdString());
      std::printf("\nwrote %s\n", plot_file.c_str());
    }
  } catch (const rivage::Error& e) {
    std::fprintf(stderr, "compare_truth: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
