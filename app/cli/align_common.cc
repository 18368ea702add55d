#include "app/cli/align_common.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "app/cli/child_program.h"
#include "core/align/matrix_image.h"
#include "core/slam/slam_result_reader.h"
#include "core/util/file.h"
#include "core/util/image_io.h"
#include "core/util/json_writer.h"
#include "core/util/text.h"

namespace rivage::cli {

void AddAlignOptions(ArgParser* args) {
  args->AddOption("step-s", "S", "subsample the surveys to one frame every S seconds", "3");
  args->AddOption("window-m", "M", "compare only frames within M metres (GPS)", "20");
  args->AddOption("window-deg", "D", "... and D degrees of view direction (compass + pan)", "20");
  args->AddOption("model", "FILE", "cnn: the network (ONNX .onnx, Caffe .prototxt, ...)");
  args->AddOption("weights", "FILE", "cnn: the weights beside a Caffe .prototxt (.caffemodel)");
  args->AddOption("layer", "NAME", "cnn: the layer used as descriptor (default: the output)");
  args->AddOption("shore-weight", "W",
                  "slam: weight of the distance between the observed shore points' centroids", "0");
  args->AddOption("threads", "N", "threads (0: all cores)", "0");
  args->AddOption("cache-dir", "DIR", "feature cache folder (default: SURVEY/cache/align)");
  args->AddFlag("no-cache", "compute every feature afresh, and keep none");
}

align::AlignOptions AlignOptionsFrom(const ArgParser& args) {
  align::AlignOptions o;
  o.step_s = args.GetDouble("step-s");
  o.window_m = args.GetDouble("window-m");
  o.window_deg = args.GetDouble("window-deg");
  o.cnn_model = args.Get("model");
  o.cnn_weights = args.Get("weights");
  o.cnn_layer = args.Get("layer");
  o.slam_shore_weight = args.GetDouble("shore-weight");
  o.threads = args.GetInt("threads");
  o.cache_dir = args.Get("cache-dir");
  o.use_cache = !args.Flag("no-cache");
  o.run_slam = ChildProcessSlamRunner();
  return o;
}

align::SlamRunner ChildProcessSlamRunner() {
  return [](const std::string& survey_dir, Feedback* feedback) {
    const std::string out = slam::SlamDirOf(survey_dir);
    std::fprintf(stderr, "no SLAM results in %s: running rivage-cli slam first\n", out.c_str());
    const int code =
        RunChildProgram(SiblingProgram("rivage-cli-slam"), {survey_dir, "--out", out}, feedback);
    if (code != kExitOk && code != kExitInputProblems)
      throw Error("rivage-cli slam " + survey_dir + " failed (exit " + std::to_string(code) + ")");
  };
}

std::string AlignReportJson(const align::AlignResult& r, const align::AlignOptions& o,
                            const std::string& a_dir, const std::string& b_dir) {
  const align::AlignStats& s = r.stats;
  JsonWriter j;
  j.BeginObject();
  j.Field("method", r.alignment.method);
  j.Field("a", r.alignment.a_id).Field("b", r.alignment.b_id);
  j.Field("a_dir", a_dir).Field("b_dir", b_dir);
  j.Field("step_s", o.step_s).Field("window_m", o.window_m).Field("window_deg", o.window_deg);
  j.Field("frames_a", s.frames_a).Field("frames_b", s.frames_b);
  j.Field("pairs_total", s.pairs_total).Field("pairs_scored", s.pairs_scored);
  j.Field("window_skipped",
          s.pairs_total ? 1.0 - static_cast<double>(s.pairs_scored) / s.pairs_total : 0.0);
  j.Field("matched", static_cast<int64_t>(r.alignment.matches.size()));
  j.Field("images_missing_a", s.images_missing_a).Field("images_missing_b", s.images_missing_b);
  j.Field("features_cached", s.features_cached).Field("features_computed", s.features_computed);
  if (align::IsAppearanceMethod(o.method)) {
    j.Field("path_cells", static_cast<int64_t>(r.path.size()));
    j.Field("path_gaps", s.path_gaps).Field("path_mean_cost", s.path_mean_cost);
  }
  j.Field("features_s", s.features_s).Field("matrix_s", s.matrix_s).Field("path_s", s.path_s);
  j.Field("time_s", s.time_s);
  j.EndObject();
  return j.str() + "\n";
}

void WriteFolderWhole(const std::string& dir, const std::function<void(const std::string&)>& fn) {
  if (IsDirectory(dir)) {
    fn(dir);  // each file is written whole (temporary name + rename)
    return;
  }
  const std::string partial = dir + ".partial-" + std::to_string(getpid());
  CreateDirectories(partial);
  std::error_code ec;
  try {
    fn(partial);
  } catch (...) {
    std::filesystem::remove_all(partial, ec);
    throw;
  }
  std::filesystem::rename(partial, dir, ec);
  if (ec) {
    std::filesystem::remove_all(partial, ec);
    throw Error(dir + ": cannot create the output folder: " + ec.message());
  }
}

void WriteAlignOutputs(const std::string& dir, const align::AlignResult& result,
                       const align::AlignOptions& options, const std::string& a_dir,
                       const std::string& b_dir) {
  WriteFolderWhole(dir, [&](const std::string& folder) {
    align::WriteAlignmentCsv(JoinPath(folder, "alignment.csv"), result.alignment);
    align::WriteCostMatrixCsv(JoinPath(folder, "matrix.csv"), result.matrix);
    align::WritePathCsv(JoinPath(folder, "path.csv"), result.matrix, result.path);
    // WriteImage picks the format by extension: the temporary name keeps ".png".
    const std::string png = JoinPath(folder, "matrix.png");
    const std::string tmp = JoinPath(folder, ".matrix.partial.png");
    WriteImage(tmp, align::RenderCostMatrix(result.matrix, result.path));
    if (std::rename(tmp.c_str(), png.c_str()) != 0) throw Error(png + ": cannot write");
    WriteTextFile(JoinPath(folder, "report.json"), AlignReportJson(result, options, a_dir, b_dir));
  });
}

}  // namespace rivage::cli
