// rivage-cli register: SIFT Flow registration of one image pair (paper §6.2–6.3).
#include <malloc.h>
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/opencv_flows.h"
#include "app/cli/progress_bar.h"
#include "core/flow/big_block_arena.h"
#include "core/flow/flicker_gif.h"
#include "core/flow/flo_io.h"
#include "core/flow/flow_eval.h"
#include "core/flow/flow_tools.h"
#include "core/flow/sift_flow.h"
#include "core/util/atomic_output.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "core/util/file.h"
#include "core/util/image_io.h"
#include "core/util/json_writer.h"
#include "core/util/plugin.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage::cli {
namespace {

cv::Mat ReadInput(const std::string& path, ImageMode mode) {
  if (!FileExists(path)) throw Error(path + ": no such file");
  return ReadImage(path, mode);
}

void ParseSize(const std::string& text, int* w, int* h) {
  const size_t x = text.find('x');
  const auto pw = x == std::string::npos ? std::nullopt : ParseInteger(text.substr(0, x));
  const auto ph = x == std::string::npos ? std::nullopt : ParseInteger(text.substr(x + 1));
  if (!pw || !ph || *pw < 16 || *ph < 16 || *pw > 8192 || *ph > 8192) {
    throw UsageError("option --size: '" + text + "' is not WxH (e.g. 320x240, each 16..8192)");
  }
  *w = static_cast<int>(*pw);
  *h = static_cast<int>(*ph);
}

struct BenchRow {
  std::string method;
  double seconds = 0;
  double energy = 0;
  flow::FlowErrorStats error;
  bool has_error = false;
};

// Grows the process heap by `bytes` and hands them back to malloc, which keeps them
// (M_TRIM_THRESHOLD above) for the run's small buffers (images, flows, labels: 54 bytes a pixel
// at 704x480's peak, massif); the engine's big ones have the BigBlockArena. Returns the span to
// fault in, whole 2 MB pages, which the Prefaulter advises to the page size it chooses: growing
// the heap takes the address space's lock for writing, so it is done here, before another
// thread faults pages in. A huge page only backs a whole aligned 2 MB inside the advised
// range: the block handed out first fills the gap up to the first one and is never used, so
// that the buffers after it land in the span (at 320x240 the heap took ~600 faults of 4 kB
// pages below and above the advised range before).
flow::BigBlockArena::Span GrowHeap(size_t bytes) {
  constexpr uintptr_t kHuge = uintptr_t{2} << 20;
  const size_t length = (bytes + kHuge - 1) / kHuge * kHuge;
  char* p = static_cast<char*>(std::malloc(length + kHuge));
  if (p == nullptr) return {};
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  flow::BigBlockArena::Span span;
  span.start = reinterpret_cast<char*>(begin);
  span.size = length;
  std::free(p);
  // Malloc carves the next blocks from where p was (the freed block joined the heap's top);
  // the gap's pages past its header are never touched. Kept in a static: not a leak.
  static void* gap = nullptr;
  constexpr size_t kHeader = 64;  // malloc's chunk header and alignment, with room to spare
  const size_t gap_bytes = begin - reinterpret_cast<uintptr_t>(p);
  if (gap == nullptr && gap_bytes > 2 * kHeader) gap = std::malloc(gap_bytes - kHeader);
  return span;
}

// Faults memory in on a thread of its own: first a probe of `first` (the engine's arena) that
// chooses the page size (PageSizeChoice), then the rest of `first`, then `later` (the heap's
// span, needed from the finest level on). With 4 kB pages (cheap wherever they are first
// written) all of it after the probe runs only when a core would idle (SCHED_IDLE), and the
// engine goes on at once: 320x240 47 against 57 ms (docs/benchmarks.md, "Eighth round"). With
// huge pages (dear when the host has taken them back) the arena comes first at full priority
// and the engine's second pyramid waits for it (WaitFirst), as measured best on the VMs where
// they win; the heap's span still in idle time. What it has not reached when stopped faults in
// where it is used.
class Prefaulter {
 public:
  ~Prefaulter() { Stop(); }
  void Start(flow::BigBlockArena::Span first, flow::BigBlockArena::Span later) {
    if (thread_.joinable()) return;
    // 4 kB pages until PageSizeChoice has chosen (its first probe is of them): before any
    // other thread can fault a page in.
    flow::BigBlockArena::AdvisePages(first, flow::PageSizeChoice::Page::kSmall);
    flow::BigBlockArena::AdvisePages(later, flow::PageSizeChoice::Page::kSmall);
    thread_ = std::thread([this, first, later] {
      // The first 4 MB decide: the heap's span takes the winner from then on, wherever its
      // buffers are first written.
      const size_t probe = std::min(first.size, size_t{4} << 20);
      flow::BigBlockArena::FaultIn({first.start, probe}, &stop_, &choice_);
      flow::BigBlockArena::AdvisePages(later, choice_.Next());
      const bool small = choice_.small();
      if (small) Idle();
      flow::BigBlockArena::FaultIn({first.start + probe, first.size - probe}, &stop_, &choice_);
      if (!small) Idle();
      flow::BigBlockArena::FaultIn(later, &stop_, &choice_);
    });
  }
  // Until the thread idles: `first` is in, or 4 kB pages were chosen (at once when never started).
  void WaitFirst() {
    if (!thread_.joinable()) return;
    std::unique_lock<std::mutex> lock(mutex_);
    first_in_.wait(lock, [this] { return first_done_; });
  }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  // What was learnt of fresh pages' cost here (after Stop).
  const flow::PageSizeChoice& choice() const { return choice_; }

 private:
  // From here on the thread runs only when a core would idle; WaitFirst returns.
  void Idle() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      first_done_ = true;
    }
    first_in_.notify_all();
    sched_param param{};
    pthread_setschedparam(pthread_self(), SCHED_IDLE, &param);  // best effort
  }
  flow::PageSizeChoice choice_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable first_in_;
  bool first_done_ = false;
  std::thread thread_;
};

// The size both images will have, from --size or else their headers (a moment's read); empty
// when a header cannot be read or the two differ (the decoding then says what is wrong), and
// beyond 16 M pixels, which a corrupt header may claim: the memory then waits for the images.
cv::Size ExpectedSize(const std::string& path_a, const std::string& path_b, int w, int h) {
  if (w > 0) return cv::Size(w, h);
  constexpr double kMaxPixels = 1 << 24;
  try {
    const cv::Size a = ReadImageSize(path_a), b = ReadImageSize(path_b);
    return a == b && static_cast<double>(a.width) * a.height <= kMaxPixels ? a : cv::Size();
  } catch (const Error&) {
    return cv::Size();
  }
}

template <typename F>
double MedianSeconds(int runs, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    Timer timer;
    f();
    t.push_back(timer.ElapsedSeconds());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int RunRegister(int argc, char** argv) {
  ArgParser args(
      "register A B --out DIR",
      "Registers image B onto image A with SIFT Flow (shore-biased with --mask) and writes\n"
      "flow.flo (A's pixels -> B, Middlebury format), warped.png (B warped onto A), cost.png,\n"
      "consistency.png, flicker.gif and report.json into DIR.");
  args.AddPositional("A", "reference image");
  args.AddPositional("B", "image registered onto A");
  args.AddOption("out", "DIR",
                 "output folder: created whole at the end, or replaced whole if an earlier "
                 "register made it");
  args.AddFlag("force", "replace DIR even if it holds other files (they are deleted)");
  args.AddOption("mask", "M.png",
                 "shore mask in A's frame: 8-bit, nonzero = shore (data term x1.5)");
  args.AddOption("size", "WxH", "resize both images to exactly WxH first (area interpolation)");
  args.AddOption("levels", "N", "pyramid levels (--release-model: 4, as the release)", "5");
  args.AddOption("threads", "N", "threads, 0 = all cores", "0");
  args.AddOption("tolerance", "T", "a level stops when its energy gains less than T (relative)",
                 "1e-3");
  args.AddOption("patience", "K", "for K iterations in a row; 0 = every iteration, as the original",
                 "3");
  args.AddFlag("multigrid",
               "start each level's BP from its 2x2-grouped problem (the release's hierarchy): "
               "the default");
  args.AddFlag("no-multigrid", "start each level's BP from zero messages (before 2026-12-15)");
  args.AddFlag("release-model",
               "the original release's model: its descriptor, pyramid, window seeding, outside "
               "cost, 4 levels and --multigrid");
  args.AddOption("descriptor", "lowe|release",
                 "dense SIFT: the release's (colour) or Rivage's earlier one (gray, Lowe's "
                 "clipping); the default before 2026-12-23 was --descriptor lowe --pyramid "
                 "decimate --levels 4",
                 "release");
  args.AddOption("pyramid", "decimate|release",
                 "descriptor pyramid and window seeding: the release's or Rivage's earlier one",
                 "release");
  args.AddOption("outside-cost", "median|release",
                 "cost of a match outside B: a sampled median or the release's rule");
  args.AddOption("grid-iterations", "N", "BP iterations of each grouped problem", "2");
  args.AddFlag("no-consistency", "skip the backward flow and the forward-backward check");
  args.AddOption("consistency-level", "K",
                 "the backward flow of the check stops at pyramid level K: 0 = full resolution "
                 "(threshold 1 px), 1 = half, doubled (1.5 px)",
                 "1");
  args.AddFlag("bench",
               "also time OpenCV's DIS, Farneback and DeepFlow on the pair and print a table");
  args.AddOption("runs", "N", "with --bench: timed runs per method (median)", "3");
  args.AddOption("truth-disparity", "GT.png",
                 "with --bench: stereo ground truth (8-bit, 0 = unknown) for EPE");
  args.AddOption("truth-flo", "T.flo",
                 "with --bench: dense ground-truth flow (at the registered size) for EPE");
  args.AddFlag("quiet", "no progress bar");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  if (!args.Has("out")) {
    std::fprintf(stderr, "rivage-cli: --out DIR is required\n\n%s", args.Usage().c_str());
    return kExitUsage;
  }
  Timer process_timer;
  // Keep freed blocks in the heap: each pyramid level reallocates tens of MB, and fresh
  // pages are costly to fault in on this project's VMs.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // One heap for every thread: what the second image's pyramid and the (shorter) backward
  // flow free on their thread is then reused by the forward flow instead of staying in a
  // thread's own arena (peak RSS, measured in docs/benchmarks.md).
  mallopt(M_ARENA_MAX, 1);
  // --release-model brings the release's four levels unless --levels says otherwise.
  flow::SiftFlowOptions release;
  release.UseReleaseModel();
  const int levels = args.Has("levels") || !args.Flag("release-model") ? args.GetInt("levels", 1, 8)
                                                                       : release.pyramid_levels;
  const std::string path_a = args.positional()[0], path_b = args.positional()[1];
  int w = 0, h = 0;
  if (args.Has("size")) ParseSize(args.Get("size"), &w, &h);
  flow::SiftFlowOptions options;
  options.num_threads = args.GetInt("threads", 0, 1024);
  options.tolerance = args.GetDouble("tolerance", 0.0, 1.0);
  options.patience = args.GetInt("patience", 0, 1000);
  if (args.Flag("no-consistency")) options.consistency_threshold = 0;
  options.consistency_level = args.GetInt("consistency-level", 0, 7);
  if (args.Flag("multigrid") && args.Flag("no-multigrid")) {
    std::fprintf(stderr, "rivage-cli: --multigrid and --no-multigrid exclude each other\n");
    return kExitUsage;
  }
  if (args.Flag("no-multigrid")) options.multigrid = false;
  if (args.Flag("release-model")) options.UseReleaseModel();
  // Each part of the model on its own (after --release-model, so they can override it).
  options.pyramid_levels = levels;
  auto choice = [&](const char* name, const char* first, const char* second) {
    const std::string v = args.Get(name);
    if (v != first && v != second) {
      throw UsageError(
          StringPrintf("option --%s: '%s' is neither %s nor %s", name, v.c_str(), first, second));
    }
    return v == second;
  };
  if (args.Has("descriptor")) {
    options.sift.descriptor = choice("descriptor", "lowe", "release")
                                  ? flow::SiftDescriptor::kRelease
                                  : flow::SiftDescriptor::kLowe;
  }
  if (args.Has("pyramid")) {
    options.pyramid = choice("pyramid", "decimate", "release") ? flow::SiftPyramidModel::kRelease
                                                               : flow::SiftPyramidModel::kDecimate;
  }
  if (args.Has("outside-cost")) {
    options.release_outside_cost = choice("outside-cost", "median", "release");
  }
  options.grid_iterations = args.GetInt("grid-iterations", 0, 1000);
  CheckOptions(options);
  // The engine's big buffers (SiftFlowArenaPeak of them) and the heap take pages faulted in
  // ahead, kept from one phase to the next, in 4 kB or huge pages, whichever PageSizeChoice
  // finds cheaper here (0.3 against 0.05–2 ms per MB on the VMs of 2026-12-24,
  // docs/benchmarks.md): the arena's on a thread of its own while the images are decoded and
  // the descriptor pyramids made, the heap's after it, in idle time.
  Prefaulter prefaulter;
  const auto prefault = [&](cv::Size size) {
    flow::BigBlockArena::Span reserve;
    if (flow::kBigBlockArenaInUse) {
      flow::BigBlockArena::Get().SetRetain(true);
      reserve = flow::BigBlockArena::Get().MapReserve(
          flow::SiftFlowArenaPeak(size.width, size.height, options));
    }
    prefaulter.Start(reserve, GrowHeap(static_cast<size_t>(size.area()) * 56));
  };
  const cv::Size expected = ExpectedSize(path_a, path_b, w, h);
  if (!expected.empty()) prefault(expected);
  // The two images are decoded (and resized) on two threads: part of every run's fixed cost.
  auto load = [&](const std::string& path) {
    cv::Mat image = ReadInput(path, ImageMode::kColor);
    return w > 0 ? flow::ResizeArea(image, w, h) : image;
  };
  std::future<cv::Mat> loading_b = std::async(std::launch::async, load, path_b);
  cv::Mat a = load(path_a);
  cv::Mat b = loading_b.get();
  if (w == 0 && a.size() != b.size()) {
    throw Error(StringPrintf("%s is %dx%d but %s is %dx%d: give --size WxH to register them",
                             path_a.c_str(), a.cols, a.rows, path_b.c_str(), b.cols, b.rows));
  }
  cv::Mat mask;
  if (args.Has("mask")) {
    const std::string path_m = args.Get("mask");
    mask = ReadInput(path_m, ImageMode::kGray);
    if (mask.size() != a.size()) {
      if (!args.Has("size")) {
        throw Error(StringPrintf("%s is %dx%d, not the size of %s (%dx%d)", path_m.c_str(),
                                 mask.cols, mask.rows, path_a.c_str(), a.cols, a.rows));
      }
      cv::resize(mask, mask, a.size(), 0, 0, cv::INTER_NEAREST);
    }
  }
  const bool quiet = args.Flag("quiet") || args.Flag("bench");
  ProgressBar bar("register");
  Feedback feedback([&](double f, const std::string& m) {
    if (!quiet) bar.Update(f, m);
  });
  const InterruptGuard interrupt(&feedback);  // before the outputs, so a signal cleans them up
  // The outputs are written into a staging folder that replaces DIR whole at the end: a kill
  // leaves DIR as it was (one earlier run's outputs) or this run's, never a mix.
  OutputFolder out(args.Get("out"), "register", args.Flag("force"));
  if (expected.empty()) prefault(a.size());  // a header could not be read
  // Image 2's pyramid goes to the thread that waits here until the prefaulter idles (at once
  // with 4 kB pages, once the arena is in with huge ones), unless image 1's is done first.
  const auto wait_for_memory = [&] { prefaulter.WaitFirst(); };
  const flow::SiftFlowResult result =
      flow::ComputeSiftFlow(a, b, mask, options, &feedback, wait_for_memory);
  if (!quiet) bar.Finish();
  prefaulter.Stop();
  // The outputs, on two threads of about equal work (at 320x240: 3.4 + 1.1 ms against 3 +
  // 1.4 + 0.2 ms): the PNGs of the warped image and of the cost on one, the GIF, the flow
  // and the consistency map on the other.
  const cv::Mat warped = flow::WarpByFlow(b, result.flow);
  std::future<void> writing = std::async(std::launch::async, [&] {
    WriteImage(out.File("warped.png"), warped);
    // Full scale 4000: a poor match of two unit-norm 128-D descriptors scaled by 255.
    WriteImage(out.File("cost.png"), flow::CostToImage(result.cost, 4000.0f));
  });
  flow::WriteFlickerGif(out.File("flicker.gif"), {a, warped}, 50);
  flow::WriteFlo(out.File("flow.flo"), result.flow);
  if (!result.consistency.empty()) WriteImage(out.File("consistency.png"), result.consistency);
  writing.get();
  feedback.ThrowIfCancelled();

  std::vector<BenchRow> rows;
  if (args.Flag("bench")) {
    const int runs = args.GetInt("runs", 1, 1000);
    cv::Mat truth_disp, truth_flo;
    if (args.Has("truth-disparity"))
      truth_disp = ReadInput(args.Get("truth-disparity"), ImageMode::kGray);
    if (args.Has("truth-flo")) truth_flo = flow::ReadFlo(args.Get("truth-flo"));
    const flow::SiftPyramid pa = flow::BuildSiftPyramid(a, options),
                            pb = flow::BuildSiftPyramid(b, options);
    auto add_row = [&](const std::string& name, double seconds, const cv::Mat& flow) {
      BenchRow row;
      row.method = name;
      row.seconds = seconds;
      row.energy = flow::SiftFlowEnergyOf(pa.levels[0], pb.levels[0], flow, mask, options);
      if (!truth_disp.empty()) {
        row.error = flow::EvaluateAgainstDisparity(flow, truth_disp);
        row.has_error = true;
      } else if (!truth_flo.empty()) {
        row.error = flow::EvaluateAgainstFlow(flow, truth_flo);
        row.has_error = true;
      }
      rows.push_back(row);
    };
    flow::SiftFlowOptions no_check = options;
    no_check.consistency_threshold = 0;
    flow::SiftFlowResult r;
    double t = MedianSeconds(runs, [&] { r = flow::ComputeSiftFlow(a, b, mask, no_check); });
    add_row("rivage-siftflow", t, r.flow);
    t = MedianSeconds(runs, [&] { r = flow::ComputeSiftFlow(a, b, mask, options); });
    add_row("rivage-siftflow+fb-check", t, r.flow);
    cv::Mat ga, gb;
    cv::cvtColor(a, ga, cv::COLOR_BGR2GRAY);
    cv::cvtColor(b, gb, cv::COLOR_BGR2GRAY);
    // OpenCV's flows (a plugin, opencv_flows.h), each run from a fresh output (DIS refines a
    // flow it is given instead of starting from zero); left out, with a note, when the plugin
    // is missing.
    std::string tried;
    const auto opencv_flow = reinterpret_cast<OpenCvFlowFn>(
        OpenPluginSymbol(kOpenCvFlowsPlugin, "RivageOpenCvFlow", &tried));
    if (opencv_flow == nullptr) {
      std::fprintf(stderr, "note: %s not found (looked for %s); OpenCV's rows left out\n",
                   kOpenCvFlowsPlugin, tried.c_str());
    }
    for (const char* method : kOpenCvFlows) {
      if (opencv_flow == nullptr) break;
      cv::Mat flow;
      std::string error;
      const double seconds = MedianSeconds(runs, [&] {
        flow = cv::Mat();
        if (!opencv_flow(method, &ga, &gb, &flow, &error)) throw Error(error);
      });
      add_row(method, seconds, flow);
    }
    std::printf("pair %s / %s at %dx%d, %d run(s) each (median)\n", path_a.c_str(), path_b.c_str(),
                a.cols, a.rows, runs);
    std::printf("%-26s %10s %14s %10s %10s %10s\n", "method", "time_s", "siftflow_E", "med_EPE",
                "<=1px", "<=3px");
    for (const BenchRow& row : rows) {
      if (row.has_error) {
        std::printf("%-26s %10.4f %14.4g %10.3f %9.1f%% %9.1f%%\n", row.method.c_str(), row.seconds,
                    row.energy, row.error.median_epe, 100 * row.error.within_1px,
                    100 * row.error.within_3px);
      } else {
        std::printf("%-26s %10.4f %14.4g %10s %10s %10s\n", row.method.c_str(), row.seconds,
                    row.energy, "-", "-", "-");
      }
    }
  }

  JsonWriter json;
  json.BeginObject();
  json.Field("image_a", path_a).Field("image_b", path_b);
  json.Field("width", a.cols).Field("height", a.rows);
  json.Field("mask", args.Has("mask") ? args.Get("mask") : std::string());
  json.Field("energy", result.energy).Field("normalized_energy", result.normalized_energy);
  json.Field("data_energy", result.data_energy);
  json.Key("consistency");
  result.consistent_fraction >= 0 ? json.Value(result.consistent_fraction) : json.Null();
  json.Field("sift_s", result.sift_seconds).Field("flow_s", result.total_seconds);
  json.Field("time_s", process_timer.ElapsedSeconds());
  // How fresh memory was faulted in (bench/siftflow_vs_original.sh counts the runs of each).
  const flow::PageSizeChoice& pages = prefaulter.choice();
  json.Key("fresh_pages")
      .BeginObject()
      .Field("pages", pages.small() ? "4k" : "huge")
      .Field("huge_ms_per_2mb", pages.huge_ms())
      .Field("small_ms_per_2mb", pages.small_ms())
      .EndObject();
  json.Key("levels").BeginArray();
  for (const flow::SiftFlowLevel& l : result.levels) {
    json.BeginObject()
        .Field("width", l.width)
        .Field("height", l.height)
        .Field("radius", l.radius)
        .Field("iterations", l.iterations)
        .Field("energy", l.energy)
        .Field("seconds", l.seconds)
        .EndObject();
  }
  json.EndArray();
  json.Key("options")
      .BeginObject()
      .Field("alpha", static_cast<double>(options.alpha))
      .Field("d", static_cast<double>(options.truncation))
      .Field("eta", static_cast<double>(options.eta))
      .Field("descriptor",
             options.sift.descriptor == flow::SiftDescriptor::kRelease ? "release" : "lowe")
      .Field("pyramid",
             options.pyramid == flow::SiftPyramidModel::kRelease ? "release" : "decimate")
      .Field("pyramid_levels", options.pyramid_levels)
      .Field("top_radius", options.top_radius)
      .Field("lower_radius", options.lower_radius)
      .Field("top_iterations", options.top_iterations)
      .Field("lower_iterations", options.lower_iterations)
      .Field("mask_weight", static_cast<double>(options.mask_weight))
      .EndObject();
  if (!rows.empty()) {
    json.Key("bench").BeginArray();
    for (const BenchRow& row : rows) {
      json.BeginObject()
          .Field("method", row.method)
          .Field("seconds", row.seconds)
          .Field("siftflow_energy", row.energy);
      if (row.has_error) {
        json.Field("median_epe", row.error.median_epe)
            .Field("within_1px", row.error.within_1px)
            .Field("within_3px", row.error.within_3px)
            .Field("pixels", static_cast<int64_t>(row.error.pixels));
      }
      json.EndObject();
    }
    json.EndArray();
  }
  json.EndObject();
  out.WriteFile("report.json", json.str() + "\n");
  feedback.ThrowIfCancelled();
  out.Commit();
  if (!args.Flag("bench")) {
    std::printf("registered %s onto %s (%dx%d): energy %.6g, consistency %s, %.3f s\n",
                path_b.c_str(), path_a.c_str(), a.cols, a.rows, result.energy,
                result.consistent_fraction >= 0
                    ? StringPrintf("%.3f", result.consistent_fraction).c_str()
                    : "n/a",
                process_timer.ElapsedSeconds());
  }
  return kExitOk;
}

}  // namespace rivage::cli
