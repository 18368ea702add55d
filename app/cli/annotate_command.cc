// rivage-cli annotate: a change marked on one image of a registered pair.
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "core/export/project_export.h"
#include "core/project/project.h"

namespace rivage::cli {

int RunAnnotate(int argc, char** argv) {
  ArgParser args(
      "annotate P.rivage --comparison C (--pair K --image a|b --polygon \"x,y x,y x,y ...\" | "
      "--candidate N) --category NAME",
      "Stores a change annotation: a polygon (pixels of the frame's image; a rectangle is\n"
      "four points) on image a (reference) or b (target) of pair K of comparison C, with a\n"
      "category (vegetation_growth, vegetation_loss, fallen_tree, object_added,\n"
      "object_removed, water_level, erosion, other, or a new lower-case name), a note and a\n"
      "severity. It is attached to the 3D place under the polygon's centre (camera pose and\n"
      "SLAM shore map). --candidate N accepts suggested candidate N instead (its id, as\n"
      "`changes --json` prints it): its box becomes the polygon and the candidate is marked\n"
      "accepted. Prints the new annotation's id.");
  args.AddPositional("P.rivage", "the project file");
  args.AddOption("comparison", "C", "the comparison's id");
  args.AddOption("pair", "K", "the pair's index, from 0");
  args.AddOption("image", "a|b", "the image the polygon is drawn on", "a");
  args.AddOption("polygon", "\"x,y ...\"", "at least three points, pixels");
  args.AddOption("candidate", "N", "accept this suggested candidate (its id) instead");
  args.AddOption("category", "NAME", "what changed");
  args.AddOption("note", "TEXT", "free text");
  args.AddOption("severity", "1-3", "1 minor, 2 notable, 3 major", "1");
  args.AddOption("author", "NAME", "who annotates (default: $USER)");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  const bool candidate = args.Has("candidate");
  std::vector<const char*> required = {"comparison", "category"};
  if (!candidate) required.insert(required.end(), {"pair", "polygon"});
  for (const char* name : required) {
    if (!args.Has(name)) {
      std::fprintf(stderr, "rivage-cli annotate: --%s is required\n\n%s", name,
                   args.Usage().c_str());
      return kExitUsage;
    }
  }
  if (candidate && (args.Has("pair") || args.Has("polygon"))) {
    std::fprintf(stderr,
                 "rivage-cli annotate: --candidate takes the candidate's pair and box; give "
                 "no --pair or --polygon with it\n");
    return kExitUsage;
  }
  const std::string image = args.Get("image");
  if (image != "a" && image != "b") {
    std::fprintf(stderr, "rivage-cli annotate: --image must be a or b, not '%s'\n", image.c_str());
    return kExitUsage;
  }
  changes::Annotation a;
  a.comparison = args.GetInt("comparison");
  a.image = image[0];
  a.category = args.Get("category");
  a.note = args.Get("note");
  a.severity = args.GetInt("severity");
  const char* user = std::getenv("USER");
  a.author = args.Has("author") ? args.Get("author") : (user ? user : "");
  project::Project project = project::Project::Open(args.positional()[0]);
  int64_t id = 0;
  if (candidate) {
    id = exports::AcceptCandidate(
        project, a.comparison, args.GetInt64("candidate", 1, std::numeric_limits<long long>::max()),
        a);
  } else {
    a.pair = args.GetInt("pair");
    a.polygon = changes::ParsePolygon(args.Get("polygon"));
    id = exports::AnnotatePair(project, a);
  }
  std::printf("%lld\n", static_cast<long long>(id));
  return kExitOk;
}

}  // namespace rivage::cli
