// Survey import speed: a real survey's CSV has ~41,000 rows (70 minutes at 10 fps).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/survey/symphony_importer.h"

namespace rivage {
namespace {

// Rows shaped like the dataset's (same column count, magnitudes and float formatting).
std::string SurveyCsv(int rows) {
  std::string text =
      "%t_sec,seq,x,y,theta,pan,tilt,fx,fy,cx,cy,width,height,omega,battery,rc -- /bags/a.bag\n";
  char line[256];
  for (int i = 0; i < rows; ++i) {
    const double a = i * 1e-4;
    std::snprintf(
        line, sizeof(line),
        "%.6f,%d.000000,%.6f,%.6f,%.6f,1.569978,0.199948,759.308012,690.439840,370.915450,"
        "250.909693,704.000000,480.000000,%.6f,15.600000,1.000000\n",
        1389015182.7 + 0.1 * i, i, 296866.75 + 200 * std::cos(a), 5442698.88 + 100 * std::sin(a),
        std::fmod(a, 6.28) - 3.14, 0.01 * std::sin(i * 0.1));
    text += line;
  }
  return text;
}

void BM_ParseSymphonyCsv(benchmark::State& state) {
  const std::string text = SurveyCsv(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Survey survey;
    ImportReport report;
    ParseSymphonyCsv(text, "bench.csv", SymphonyImportOptions(), &survey, &report);
    benchmark::DoNotOptimize(survey.frames.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_ParseSymphonyCsv)->Arg(421)->Arg(41000)->Unit(benchmark::kMillisecond);

// Baseline in the same run: the obvious iostream parser (getline + stod per field), which
// is what the importer's from_chars-based parser is measured against.
void BM_BaselineIostreamParse(benchmark::State& state) {
  const std::string text = SurveyCsv(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::istringstream in(text);
    std::string line, field;
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '%') continue;
      std::istringstream fields(line);
      std::vector<double> row;
      while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
      rows.push_back(std::move(row));
    }
    benchmark::DoNotOptimize(rows.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_BaselineIostreamParse)->Arg(41000)->Unit(benchmark::kMillisecond);

// The whole folder import: read the file, parse, list the 42 image folders.
void BM_ImportSymphonySurvey(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "rivage-import-bench" / "140106";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "image_auxilliary.csv") << SurveyCsv(41000);
  for (int folder = 0; folder <= 40; folder += 8)
    std::filesystem::create_directories(dir / ("00" + std::to_string(10 + folder)));
  for (auto _ : state) {
    ImportReport report;
    Survey survey = ImportSymphonySurvey(dir.string(), SymphonyImportOptions(), &report);
    benchmark::DoNotOptimize(survey.frames.data());
  }
  std::filesystem::remove_all(dir.parent_path());
}
BENCHMARK(BM_ImportSymphonySurvey)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rivage

BENCHMARK_MAIN();
