// rivage-cli annotate: a change marked on one image of a registered pair.
#include <cstdio>
#include <cstdlib>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "core/export/project_export.h"
#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "core/survey/survey.h"
#include "core/util/error.h"
#include "core/util/image_io.h"
#include "core/util/text.h"

namespace rivage::cli {

int RunAnnotate(int argc, char** argv) {
  ArgParser args(
      "annotate P.rivage --comparison C --pair K --image a|b --polygon \"x,y x,y x,y ...\" "
      "--category NAME",
      "Stores a change annotation: a polygon (pixels of the frame's image; a rectangle is\n"
      "four points) on image a (reference) or b (target) of pair K of comparison C, with a\n"
      "category (vegetation_growth, vegetation_loss, fallen_tree, object_added,\n"
      "object_removed, water_level, erosion, other, or a new lower-case name), a note and a\n"
      "severity. It is attached to the 3D place under the polygon's centre (camera pose and\n"
      "SLAM shore map). Prints the new annotation's id.");
  args.AddPositional("P.rivage", "the project file");
  args.AddOption("comparison", "C", "the comparison's id");
  args.AddOption("pair", "K", "the pair's index, from 0");
  args.AddOption("image", "a|b", "the image the polygon is drawn on", "a");
  args.AddOption("polygon", "\"x,y ...\"", "at least three points, pixels");
  args.AddOption("category", "NAME", "what changed");
  args.AddOption("note", "TEXT", "free text");
  args.AddOption("severity", "1-3", "1 minor, 2 notable, 3 major", "1");
  args.AddOption("author", "NAME", "who annotates (default: $USER)");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  for (const char* required : {"comparison", "pair", "polygon", "category"}) {
    if (!args.Has(required)) {
      std::fprintf(stderr, "rivage-cli annotate: --%s is required\n\n%s", required,
                   args.Usage().c_str());
      return kExitUsage;
    }
  }
  const std::string image = args.Get("image");
  if (image != "a" && image != "b") {
    std::fprintf(stderr, "rivage-cli annotate: --image must be a or b, not '%s'\n", image.c_str());
    return kExitUsage;
  }
  changes::Annotation a;
  a.comparison = args.GetInt("comparison");
  a.pair = args.GetInt("pair");
  a.image = image[0];
  a.polygon = changes::ParsePolygon(args.Get("polygon"));
  a.category = args.Get("category");
  a.note = args.Get("note");
  a.severity = args.GetInt("severity");
  const char* user = std::getenv("USER");
  a.author = args.Has("author") ? args.Get("author") : (user ? user : "");

  project::Project project = project::Project::Open(args.positional()[0]);
  const auto pair = project.FindPair(a.comparison, a.pair);
  if (!pair) {
    throw Error(StringPrintf("comparison %lld has no pair %d", static_cast<long long>(a.comparison),
                             a.pair));
  }
  const exports::ComparisonScene scene(project, a.comparison);
  a.frame_seq = a.image == 'a' ? pair->a_seq : pair->b_seq;
  const Survey& survey = scene.survey(a.image);
  for (const Frame& f : survey.frames) {
    if (f.seq != a.frame_seq) continue;
    const cv::Mat frame_image = ReadImage(survey.ImagePath(f));
    a.image_width = frame_image.cols;
    a.image_height = frame_image.rows;
  }
  changes::ValidateAnnotation(a);
  const cv::Rect2d box = a.BoundingBox();
  a.place = scene.PlaceOf(a.image, a.frame_seq, {box.x + box.width / 2, box.y + box.height / 2});
  labels::LabelStore store(&project);
  std::printf("%lld\n", static_cast<long long>(store.AddAnnotation(a)));
  return kExitOk;
}

}  // namespace rivage::cli
