#include <cmath>
#include <cstdio>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "core/flow/flo_io.h"
#include "core/sim/truth_flow.h"
#include "core/util/atomic_output.h"
#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::cli {

int RunTruthFlow(int argc, char** argv) {
  ArgParser args(
      "truth-flow SURVEY_A SEQ_A SURVEY_B SEQ_B --out F.flo",
      "Writes the true dense correspondence from a frame of simulated survey A to a frame of B "
      "(Middlebury .flo, NaN where the point is not visible in B).");
  args.AddPositional("SURVEY_A", "a simulated survey folder");
  args.AddPositional("SEQ_A", "image number (seq) of the frame in A");
  args.AddPositional("SURVEY_B", "a simulated survey folder of the same world");
  args.AddPositional("SEQ_B", "image number (seq) of the frame in B");
  args.AddOption("out", "F.flo", "the flow file to write");
  args.AddOption("threads", "N", "threads", "2");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  if (!args.Has("out")) {
    std::fprintf(stderr, "rivage-cli truth-flow: --out F.flo is required\n\n%s",
                 args.Usage().c_str());
    return kExitUsage;
  }
  const auto& pos = args.positional();
  auto seq = [&](size_t i, const char* name) {
    const auto v = ParseInteger(pos[i]);
    if (!v || *v < 0)
      throw UsageError(std::string(name) + ": '" + pos[i] + "' is not an image number");
    return static_cast<seq_t>(*v);
  };
  const seq_t seq_a = seq(1, "SEQ_A"), seq_b = seq(3, "SEQ_B");
  const int threads = args.GetInt("threads", 1, 1024);
  Feedback feedback;  // the computation is short: a signal is honoured before the output moves
  const InterruptGuard interrupt(&feedback);
  const cv::Mat flow = sim::TrueFlowBetweenSurveys(pos[0], seq_a, pos[2], seq_b, threads);
  // Whole or nothing: written beside the final name, then renamed.
  AtomicFile out(args.Get("out"));
  flow::WriteFlo(out.temp_path(), flow);
  feedback.ThrowIfCancelled();
  out.Commit();
  size_t known = 0;
  for (int y = 0; y < flow.rows; ++y)
    for (int x = 0; x < flow.cols; ++x) known += !std::isnan(flow.at<cv::Vec2f>(y, x)[0]);
  std::printf("wrote %s: %d x %d, %.1f %% of pixels with a true match\n", args.Get("out").c_str(),
              flow.cols, flow.rows, 100.0 * known / (static_cast<double>(flow.rows) * flow.cols));
  return kExitOk;
}

}  // namespace rivage::cli
