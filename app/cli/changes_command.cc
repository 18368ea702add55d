// rivage-cli changes: the suggested change candidates of a comparison.
#include <cstdio>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "core/export/project_export.h"
#include "core/project/project.h"
#include "core/util/feedback.h"
#include "core/util/json_writer.h"
#include "core/util/text.h"

namespace rivage::cli {

int RunChanges(int argc, char** argv) {
  ArgParser args(
      "changes P.rivage --comparison C [--top K] [--json]",
      "Suggests changes in a comparison: regions of its registered pairs where the target,\n"
      "warped onto the reference, differs beyond what the season explains (docs/changes.md).\n"
      "Stores them in the project (for the workstation to accept or reject) and prints the\n"
      "strongest: pair, image, bbox [x, y, w, h] (pixels of the reference frame), score,\n"
      "x, y (local metres), lat, lon.");
  args.AddPositional("P.rivage", "the project file");
  args.AddOption("comparison", "C", "the comparison's id");
  args.AddOption("top", "K", "print the K strongest (0: all)", "10");
  args.AddFlag("json", "print JSON");
  args.AddFlag("quiet", "no progress bar");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  if (!args.Has("comparison")) {
    std::fprintf(stderr, "rivage-cli changes: --comparison C is required\n\n%s",
                 args.Usage().c_str());
    return kExitUsage;
  }
  const int64_t comparison = args.GetInt("comparison");
  const int top = args.GetInt("top");
  project::Project project = project::Project::Open(args.positional()[0]);
  std::vector<changes::ChangeCandidate> candidates;
  {
    const bool quiet = args.Flag("quiet");
    ProgressBar bar("changes");
    Feedback feedback([&](double f, const std::string& m) {
      if (!quiet) bar.Update(f, m);
    });
    candidates = exports::SuggestComparisonChanges(project, comparison, {}, &feedback);
    if (!quiet) bar.Finish();
  }
  if (top > 0 && static_cast<int>(candidates.size()) > top) candidates.resize(top);
  const exports::ComparisonScene scene(project, comparison);
  const auto pairs = project.Pairs(comparison);
  JsonWriter json;
  json.BeginObject().Field("comparison", comparison).Key("candidates").BeginArray();
  for (const changes::ChangeCandidate& c : candidates) {
    const Eigen::Vector2d lon_lat = scene.LonLat(c.place);
    json.BeginObject()
        .Field("id", c.id)
        .Field("pair", c.pair)
        .Field("image", std::string(1, c.image))
        .Key("bbox")
        .BeginArray()
        .Value(c.bbox.x)
        .Value(c.bbox.y)
        .Value(c.bbox.width)
        .Value(c.bbox.height)
        .EndArray()
        .Field("score", c.score)
        .Field("x", c.place.x())
        .Field("y", c.place.y())
        .Field("z", c.place.z())
        .Field("lat", lon_lat.y())
        .Field("lon", lon_lat.x())
        .Field("status", c.status);
    for (const auto& p : pairs) {
      if (p.index == c.pair) json.Field("a_seq", p.a_seq).Field("b_seq", p.b_seq);
    }
    json.EndObject();
  }
  json.EndArray().EndObject();
  if (args.Flag("json")) {
    std::printf("%s\n", json.str().c_str());
  } else {
    for (const changes::ChangeCandidate& c : candidates) {
      std::printf("pair %d  bbox %d,%d %dx%d  score %.1f  at (%.1f, %.1f) m  %s\n", c.pair,
                  c.bbox.x, c.bbox.y, c.bbox.width, c.bbox.height, c.score, c.place.x(),
                  c.place.y(), c.status.c_str());
    }
  }
  return kExitOk;
}

}  // namespace rivage::cli
