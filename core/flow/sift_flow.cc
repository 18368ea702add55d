#include "core/flow/sift_flow.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "core/flow/bicubic.h"
#include "core/flow/bp_kernels.h"
#include "core/flow/dual_layer_bp.h"
#include "core/flow/flow_tools.h"
#include "core/flow/parallel.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage::flow {
namespace {

// Whether BuildSiftPyramid can leave level 0 out and make its rows where they are read: the
// release's descriptor (ReleaseSiftRows) under the release's pyramid (from level 0's rows).
bool StreamsFinestLevel(const SiftFlowOptions& options) {
  return options.sift.descriptor == SiftDescriptor::kRelease &&
         options.pyramid == SiftPyramidModel::kRelease;
}

// The level at which ComputeSiftFlow's backward flow (the consistency check's) ends.
int BackLevel(const SiftFlowOptions& options) {
  return std::min(options.consistency_level, options.pyramid_levels - 1);
}

// Per-pixel data-term weights at a level's size: 1 off the mask, mask_weight on it.
cv::Mat MaskWeights(const cv::Mat& mask, int width, int height, float mask_weight) {
  if (mask.empty()) return {};
  cv::Mat w(mask.size(), CV_32F);
  for (int y = 0; y < mask.rows; ++y) {
    const uint8_t* m = mask.ptr<uint8_t>(y);
    float* o = w.ptr<float>(y);
    for (int x = 0; x < mask.cols; ++x) o[x] = m[x] ? mask_weight : 1.0f;
  }
  if (w.cols != width || w.rows != height)
    cv::resize(w, w, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  return w;
}

// The cost of a match outside image 2, by the release's rule (its data term's histogram): 20,000
// bins of width (max − min) / 20,000 over every in-image cost, a cost c in bin c / width (not
// (c − min) / width); the first bin i where the cumulative share reaches 1/2 gives
// max(i, 1) · width + min, truncated: about the median plus the minimum.
uint16_t OutsideCost(const uint16_t* cost, size_t count) {
  constexpr uint16_t kOutside = 0xffff;
  std::vector<uint32_t> per_value(65536, 0);
  for (size_t i = 0; i < count; ++i) ++per_value[cost[i]];
  per_value[kOutside] = 0;
  double total = 0;
  int lo = -1, hi = 0;
  for (int v = 0; v < kOutside; ++v) {
    if (per_value[v] == 0) continue;
    total += per_value[v];
    if (lo < 0) lo = v;
    hi = v;
  }
  if (lo < 0) return 0;
  constexpr int kBins = 20000;
  const double width = static_cast<double>(hi - lo) / kBins;
  std::vector<double> bins(kBins, 0.0);
  for (int v = lo; v <= hi; ++v) {
    if (per_value[v] == 0) continue;
    const int bin = width > 0 ? static_cast<int>(std::min(v / width, kBins - 1.0)) : kBins - 1;
    bins[bin] += per_value[v];
  }
  double share = 0;
  for (int i = 0; i < kBins; ++i) {
    share += bins[i] / total;
    if (share >= 0.5) return static_cast<uint16_t>(std::max(i, 1) * width + lo);
  }
  return static_cast<uint16_t>(hi);
}

// The integer part of D_p(l_u, l_v) = weight_p · min(‖a(p) − b(p + c_p + l − r)‖₁, cap), one
// plane of pixels per label pair (dual_layer_bp.h); the weights and the cap are applied by
// the solver. A match outside b costs the median in-image cost (the release's rule), so
// borders neither attract nor repel. a_rows (optional): where a's descriptors are not kept,
// their maker (a gives the size only).
void BuildDataCost(const SiftImage& a, const ReleaseSiftRows* a_rows, const SiftImage& b,
                   const std::vector<int>& cu, const std::vector<int>& cv, int radius, int threads,
                   bool release_rule, std::vector<uint16_t, HugePageAllocator<uint16_t>>* cost) {
  constexpr uint16_t kOutside = 0xffff;  // above any distance (128 · 255)
  const int w = a.width, h = a.height, n = 2 * radius + 1, nn = n * n;
  const bool made = a.empty();
  RIVAGE_CHECK(
      !b.empty() && (!made || (a_rows != nullptr && a_rows->width() == w && a_rows->height() == h)),
      "SIFT Flow: no descriptors for the data term");
  const size_t plane = static_cast<size_t>(w) * h;
  cost->resize(plane * nn);
  uint16_t* out = cost->data();
  const bp_kernels::Kernels& kernels = bp_kernels::BestKernels();
  auto cost_row = [&](int y, const uint8_t* row_a) {
    for (int x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y) * w + x;
      const uint8_t* da = row_a + static_cast<size_t>(x) * SiftImage::kDims;
      const int bx0 = x + cu[p] - radius, by0 = y + cv[p] - radius;
      for (int lv = 0; lv < n; ++lv) {
        const int by = by0 + lv;
        uint16_t* o = out + static_cast<size_t>(lv) * n * plane + p;
        // Labels whose match falls inside b: [lu0, lu1).
        const int lu0 = by < 0 || by >= b.height ? n : std::clamp(-bx0, 0, n);
        const int lu1 = std::clamp(b.width - bx0, lu0, n);
        for (int lu = 0; lu < lu0; ++lu) o[lu * plane] = kOutside;
        for (int lu = lu1; lu < n; ++lu) o[lu * plane] = kOutside;
        if (lu1 > lu0) {
          bp_kernels::DistanceArgs args;
          args.a = da;
          args.b = b.at(bx0 + lu0, by);
          args.count = lu1 - lu0;
          args.out = o + lu0 * plane;
          args.out_stride = plane;
          kernels.distances(args);
        }
      }
    }
  };
  const int chunks = std::min(threads, h);
  if (made) {
    // Each chunk walks down rows of its own, making a's as it goes.
    internal::ParallelFor(chunks, [&](int t) {
      ReleaseSiftRows::Cursor cursor(*a_rows);
      std::vector<uint8_t> row_a(static_cast<size_t>(w) * SiftImage::kDims);
      for (int y = h * t / chunks; y < h * (t + 1) / chunks; ++y) {
        cursor.Describe(y, row_a.data());
        cost_row(y, row_a.data());
      }
    });
  } else {
    // Rows in blocks of 4 dealt out to the chunks in turn, so that each gets its share of the
    // rows whose windows cross b's border (cheaper).
    internal::ParallelFor(chunks, [&](int t) {
      for (int y0 = 4 * t; y0 < h; y0 += 4 * chunks) {
        for (int y = y0; y < std::min(h, y0 + 4); ++y) cost_row(y, a.at(0, y));
      }
    });
  }
  uint16_t median = 0;
  if (release_rule) {
    median = OutsideCost(out, cost->size());
  } else {
    // Median of in-image costs from a regular sample (8k values estimate it well), taken in
    // pixel-major order (pixel, then label pair).
    std::vector<uint16_t> sample;
    const size_t total = cost->size(), step = std::max<size_t>(1, total / 8192);
    sample.reserve(total / step + 1);
    for (size_t i = 0; i < total; i += step) {
      const uint16_t c = out[(i % nn) * plane + i / nn];
      if (c != kOutside) sample.push_back(c);
    }
    if (!sample.empty()) {
      std::nth_element(sample.begin(), sample.begin() + sample.size() / 2, sample.end());
      median = sample[sample.size() / 2];
    }
  }
  internal::ParallelFor(chunks, [&](int t) {
    for (int y = h * t / chunks; y < h * (t + 1) / chunks; ++y) {
      for (int x = 0; x < w; ++x) {
        const size_t p = static_cast<size_t>(y) * w + x;
        if (x + cu[p] - radius >= 0 && x + cu[p] + radius < b.width && y + cv[p] - radius >= 0 &&
            y + cv[p] + radius < b.height) {
          continue;  // the whole window lies inside b
        }
        for (int i = 0; i < nn; ++i) {
          uint16_t& o = out[i * plane + p];
          if (o == kOutside) o = median;
        }
      }
    }
  });
}

// Window centres at level k from the flow of level k+1: twice the bilinearly upsampled flow.
void UpsampleCentres(const std::vector<int>& fu, const std::vector<int>& fv, int cw, int ch, int w,
                     int h, std::vector<int>* cu, std::vector<int>* cv) {
  cu->resize(static_cast<size_t>(w) * h);
  cv->resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    const float sy = std::min(0.5f * y, static_cast<float>(ch - 1));
    const int y0 = static_cast<int>(sy), y1 = std::min(y0 + 1, ch - 1);
    const float ty = sy - y0;
    for (int x = 0; x < w; ++x) {
      const float sx = std::min(0.5f * x, static_cast<float>(cw - 1));
      const int x0 = static_cast<int>(sx), x1 = std::min(x0 + 1, cw - 1);
      const float tx = sx - x0;
      auto lerp = [&](const std::vector<int>& f) {
        const float top = (1 - tx) * f[y0 * cw + x0] + tx * f[y0 * cw + x1];
        const float bot = (1 - tx) * f[y1 * cw + x0] + tx * f[y1 * cw + x1];
        return (1 - ty) * top + ty * bot;
      };
      (*cu)[y * w + x] = static_cast<int>(std::lround(2.0f * lerp(fu)));
      (*cv)[y * w + x] = static_cast<int>(std::lround(2.0f * lerp(fv)));
    }
  }
}

// Window centres at level k from the flow of level k+1 (PyramidModel::kRelease): twice the
// coarser flow resized by imresize(·, [h w], 'bicubic'), rounded half away from zero. The two
// components on two threads when there are (~5 ms each at 704x480).
void UpsampleCentresRelease(const std::vector<int>& fu, const std::vector<int>& fv, int cw, int ch,
                            int w, int h, int threads, std::vector<int>* cu, std::vector<int>* cv) {
  const size_t n = static_cast<size_t>(w) * h;
  cu->resize(n);
  cv->resize(n);
  const int jobs = std::clamp(threads, 1, 2);
  internal::ParallelFor(jobs, [&](int chunk) {
    std::vector<double> in(static_cast<size_t>(cw) * ch), out(n);
    for (int layer = chunk; layer < 2; layer += jobs) {
      const std::vector<int>& f = layer == 0 ? fu : fv;
      std::vector<int>& c = layer == 0 ? *cu : *cv;
      std::copy(f.begin(), f.end(), in.begin());
      BicubicResize(in.data(), cw, ch, w, h, static_cast<double>(w) / cw,
                    static_cast<double>(h) / ch, out.data());
      for (size_t p = 0; p < n; ++p) c[p] = static_cast<int>(std::round(2 * out[p]));
    }
  });
}

// Runs two jobs, concurrently when `parallel` (the second on a thread of its own); an exception
// of either is rethrown here once both are done. A plain thread, not an OpenMP section: when one
// job ends first, OpenMP's idle thread would spin at the barrier (measured with perf: ~7 % of a
// 320x240 registration's CPU while the short backward flow waited for the forward one).
template <typename F1, typename F2>
void RunBoth(bool parallel, F1&& f1, F2&& f2) {
  std::exception_ptr error[2];
  auto run = [&](auto& f, std::exception_ptr* e) {
    try {
      f();
    } catch (...) {
      *e = std::current_exception();
    }
  };
  if (parallel) {
    std::thread second([&] { run(f2, &error[1]); });
    run(f1, &error[0]);
    second.join();
  } else {
    run(f1, &error[0]);
    run(f2, &error[1]);
  }
  for (const auto& e : error) {
    if (e) std::rethrow_exception(e);
  }
}

// One level's energy as the solver and SiftFlowEnergyOf both see it: the options'
// smoothness over a window of `radius` around the per-pixel centres; `eta` is the level's
// small-displacement weight (doubled per coarser level by the solver).
BpProblem LevelProblem(const SiftFlowOptions& options, int w, int h, int radius,
                       const uint16_t* cost, const cv::Mat& weights, const int* centre_u,
                       const int* centre_v, float eta) {
  BpProblem pb;
  pb.width = w;
  pb.height = h;
  pb.radius = radius;
  pb.data_cost = cost;
  pb.data_weight = weights.empty() ? nullptr : weights.ptr<float>();
  pb.data_cap = options.data_truncation;
  pb.centre_u = centre_u;
  pb.centre_v = centre_v;
  pb.alpha = options.alpha;
  pb.truncation = options.truncation;
  pb.eta = eta;
  return pb;
}

// Nearest-neighbour upsampling of a flow made at 1/scale of width × height: each pixel takes
// the flow of the coarse pixel it lies in, times scale.
cv::Mat UpsampleFlowNearest(const cv::Mat& coarse, int width, int height, int scale) {
  cv::Mat out(height, width, CV_32FC2);
  const float s = static_cast<float>(scale);
  for (int y = 0; y < height; ++y) {
    const cv::Vec2f* c = coarse.ptr<cv::Vec2f>(std::min(y / scale, coarse.rows - 1));
    cv::Vec2f* o = out.ptr<cv::Vec2f>(y);
    for (int x = 0; x < width; ++x) o[x] = s * c[std::min(x / scale, coarse.cols - 1)];
  }
  return out;
}

}  // namespace

void SiftFlowOptions::Check() const {
  sift.Check();
  RIVAGE_CHECK(pyramid_levels >= 1 && pyramid_levels <= 8,
               "SIFT Flow: pyramid_levels must be in [1, 8]");
  RIVAGE_CHECK(alpha >= 0 && truncation >= 0 && eta >= 0,
               "SIFT Flow: alpha, d and eta must be >= 0");
  RIVAGE_CHECK(data_truncation >= 0, "SIFT Flow: data_truncation must be >= 0");
  RIVAGE_CHECK(top_radius >= 0 && top_radius <= 40 && lower_radius >= 0 &&
                   lower_radius + pyramid_levels <= 40,
               "SIFT Flow: search radii must be in [0, 40]");
  RIVAGE_CHECK(top_iterations >= 0 && lower_iterations >= 0, "SIFT Flow: iterations must be >= 0");
  RIVAGE_CHECK(tolerance >= 0, "SIFT Flow: tolerance must be >= 0");
  RIVAGE_CHECK(top_grids >= 0 && top_grids <= 8 && grid_iterations >= 0,
               "SIFT Flow: top_grids must be in [0, 8] and grid_iterations >= 0");
  RIVAGE_CHECK(mask_weight > 0, "SIFT Flow: mask_weight must be > 0");
  RIVAGE_CHECK(consistency_threshold >= 0, "SIFT Flow: consistency_threshold must be >= 0");
  RIVAGE_CHECK(consistency_level >= 0 && consistency_level <= 7,
               "SIFT Flow: consistency_level must be in [0, 7]");
}

std::string SiftFlowOptions::ModelKey() const {
  const auto g = [](double v) { return StringPrintf("%.17g,", v); };
  return g(sift.cell_size) + g(sift.blur_sigma) + g(pyramid_levels) + g(alpha) + g(truncation) +
         g(eta) + g(data_truncation) + g(top_radius) + g(lower_radius) + g(top_iterations) +
         g(lower_iterations) + g(tolerance) + g(patience) + g(mask_weight) +
         g(consistency_threshold) + g(static_cast<int>(sift.descriptor)) +
         g(static_cast<int>(pyramid)) + g(release_outside_cost) + g(multigrid) + g(top_grids) +
         g(grid_iterations) + g(consistency_level) + g(sift.blur_size) + g(sift.norm_floor);
}

SiftPyramid BuildSiftPyramid(const cv::Mat& image, const SiftFlowOptions& options,
                             bool keep_finest) {
  options.Check();
  SiftPyramid pyr;
  if (!keep_finest && StreamsFinestLevel(options)) {
    pyr.finest_rows = std::make_shared<const ReleaseSiftRows>(image, options.sift);
    SiftImage& finest = pyr.levels.emplace_back();
    finest.width = image.cols;
    finest.height = image.rows;
    if (options.pyramid_levels > 1) {
      RIVAGE_CHECK(image.cols >= 4 && image.rows >= 4, "SIFT Flow: image too small for " +
                                                           std::to_string(options.pyramid_levels) +
                                                           " pyramid levels");
      pyr.levels.push_back(DownsampleSiftRelease(*pyr.finest_rows, options.num_threads));
    }
  } else {
    pyr.levels.push_back(ComputeDenseSift(image, options.sift, options.num_threads));
  }
  for (int k = static_cast<int>(pyr.levels.size()); k < options.pyramid_levels; ++k) {
    const SiftImage& prev = pyr.levels.back();
    RIVAGE_CHECK(prev.width >= 4 && prev.height >= 4, "SIFT Flow: image too small for " +
                                                          std::to_string(options.pyramid_levels) +
                                                          " pyramid levels");
    pyr.levels.push_back(options.pyramid == SiftPyramidModel::kRelease
                             ? DownsampleSiftRelease(prev, options.num_threads)
                             : DownsampleSift(prev, options.num_threads));
  }
  return pyr;
}

SiftFlowResult SiftFlowOnPyramids(const SiftPyramid& a, const SiftPyramid& b, const cv::Mat& mask,
                                  const SiftFlowOptions& options, int first_level, Feedback* stage,
                                  BpWorkspace* caller_workspace, const SiftFlowResult* coarser,
                                  const std::function<void(int)>& costed) {
  options.Check();
  const int levels = static_cast<int>(a.levels.size());
  RIVAGE_CHECK(levels >= 1 && b.levels.size() == a.levels.size(),
               "SIFT Flow: pyramids differ in depth");
  RIVAGE_CHECK(a.levels[0].width == b.levels[0].width && a.levels[0].height == b.levels[0].height,
               "SIFT Flow: images must have the same size");
  RIVAGE_CHECK(mask.empty() || (mask.type() == CV_8U && mask.cols == a.levels[0].width &&
                                mask.rows == a.levels[0].height),
               "SIFT Flow: the mask must be 8-bit, the size of image 1");
  first_level = std::clamp(first_level, 0, levels - 1);
  const int threads = internal::ResolveThreads(options.num_threads);
  Timer total_timer;
  SiftFlowResult result;
  std::vector<int> fu, fv, cu, cv;
  int fw = 0, fh = 0;
  int start = levels - 1;  // the first level solved here
  if (coarser != nullptr) {
    fw = coarser->flow.cols;
    fh = coarser->flow.rows;
    while (start > first_level && (a.levels[start].width != fw || a.levels[start].height != fh)) {
      --start;
    }
    RIVAGE_CHECK(start > first_level && coarser->flow.type() == CV_32FC2,
                 "SIFT Flow: the coarser flow is not at a coarser level of these pyramids");
    --start;
    fu.resize(static_cast<size_t>(fw) * fh);
    fv.resize(fu.size());
    for (int y = 0; y < fh; ++y) {
      const cv::Vec2f* f = coarser->flow.ptr<cv::Vec2f>(y);
      for (int x = 0; x < fw; ++x) {
        fu[static_cast<size_t>(y) * fw + x] = static_cast<int>(f[x][0]);
        fv[static_cast<size_t>(y) * fw + x] = static_cast<int>(f[x][1]);
      }
    }
    result.levels = coarser->levels;
  }
  // Work per level grows ~4× per finer level; weights for progress.
  double work_total = 0, work_done = 0;
  for (int k = start; k >= first_level; --k) work_total += std::pow(4.0, levels - 1 - k);
  cv::Mat weights;
  BpProblem pb;
  // One allocation per buffer for the whole pyramid, sized for its largest level: the data
  // cost's now, the messages' once the first level's descriptors are done with (`costed`).
  BpWorkspace own_workspace;
  BpWorkspace& workspace = caller_workspace != nullptr ? *caller_workspace : own_workspace;
  {
    size_t max_cost = 0;
    for (int k = start; k >= first_level; --k) {
      const size_t n = 2 * options.RadiusAt(k, levels) + 1;
      max_cost =
          std::max(max_cost, static_cast<size_t>(a.levels[k].width) * a.levels[k].height * n * n);
    }
    workspace.data_cost.reserve(max_cost);
  }
  std::vector<uint16_t, HugePageAllocator<uint16_t>>& cost = workspace.data_cost;
  for (int k = start; k >= first_level; --k) {
    Timer level_timer;
    const SiftImage& sa = a.levels[k];
    const SiftImage& sb = b.levels[k];
    const int w = sa.width, h = sa.height;
    if (fw == 0) {
      cu.assign(static_cast<size_t>(w) * h, 0);
      cv.assign(static_cast<size_t>(w) * h, 0);
    } else if (options.pyramid == SiftPyramidModel::kRelease) {
      UpsampleCentresRelease(fu, fv, fw, fh, w, h, threads, &cu, &cv);
    } else {
      UpsampleCentres(fu, fv, fw, fh, w, h, &cu, &cv);
    }
    const int radius = options.RadiusAt(k, levels);
    weights = MaskWeights(mask, w, h, options.mask_weight);
    BuildDataCost(sa, k == 0 ? a.finest_rows.get() : nullptr, sb, cu, cv, radius, threads,
                  options.release_outside_cost, &cost);
    if (costed) costed(k);
    // The level's messages, made after `costed` so that they may take what it freed (the
    // coarse flows of ComputeSiftFlow free each pyramid level once both have built their costs
    // on it): the buffers grow level by level.
    workspace.Grow(BpWorkspace::BufferValues(static_cast<size_t>(w) * h, 2 * radius + 1));
    if (stage != nullptr) stage->ThrowIfCancelled();

    pb = LevelProblem(options, w, h, radius, cost.data(), weights, cu.data(), cv.data(),
                      options.eta * static_cast<float>(1 << k));
    pb.iterations = k == levels - 1 ? options.top_iterations : options.lower_iterations;
    pb.tolerance = options.tolerance;
    pb.patience = options.patience;
    pb.grids = options.GridsAt(k, levels);
    pb.grid_iterations = options.grid_iterations;
    pb.num_threads = options.num_threads;
    const double level_work = std::pow(4.0, levels - 1 - k);
    const BpSolution sol = SolveDualLayerBp(pb, stage, work_done / work_total,
                                            (work_done + level_work) / work_total, &workspace);
    fu.resize(static_cast<size_t>(w) * h);
    fv.resize(static_cast<size_t>(w) * h);
    for (int p = 0; p < w * h; ++p) {
      fu[p] = cu[p] + sol.label_u[p] - radius;
      fv[p] = cv[p] + sol.label_v[p] - radius;
    }
    fw = w;
    fh = h;
    SiftFlowLevel stats;
    stats.width = w;
    stats.height = h;
    stats.radius = radius;
    stats.iterations = sol.iterations_run;
    stats.energy = sol.energy;
    stats.seconds = level_timer.ElapsedSeconds();
    result.levels.push_back(stats);
    result.energy = sol.energy;
    if (k == first_level) {
      const int n = pb.num_labels();
      double data = 0;
      for (int p = 0; p < w * h; ++p) data += pb.DataCost(p, sol.label_v[p] * n + sol.label_u[p]);
      result.data_energy = data;
      // ‖s1(p) − s2(p + w)‖₁ is the data cost at the chosen labels (exact in 16 bits), read
      // here because the descriptors may be gone (`costed`).
      result.cost.create(h, w, CV_32F);
      const size_t plane = static_cast<size_t>(w) * h;
      for (int y = 0; y < h; ++y) {
        float* c = result.cost.ptr<float>(y);
        for (int x = 0; x < w; ++x) {
          const size_t p = static_cast<size_t>(y) * w + x;
          const int qx = x + fu[p], qy = y + fv[p];
          c[x] =
              (qx < 0 || qy < 0 || qx >= sb.width || qy >= sb.height)
                  ? -1.0f
                  : static_cast<float>(
                        cost[static_cast<size_t>(sol.label_v[p] * n + sol.label_u[p]) * plane + p]);
        }
      }
    }
    work_done += level_work;
    if (stage != nullptr) {
      stage->SetProgress(work_done / work_total, "SIFT Flow level " + std::to_string(k));
    }
  }
  result.flow.create(fh, fw, CV_32FC2);
  for (int y = 0; y < fh; ++y) {
    cv::Vec2f* f = result.flow.ptr<cv::Vec2f>(y);
    for (int x = 0; x < fw; ++x) {
      const int p = y * fw + x;
      f[x] = cv::Vec2f(static_cast<float>(fu[p]), static_cast<float>(fv[p]));
    }
  }
  result.normalized_energy = result.energy / (static_cast<double>(fw) * fh);
  result.total_seconds = total_timer.ElapsedSeconds();
  return result;
}

size_t SiftFlowArenaPeak(int width, int height, const SiftFlowOptions& options) {
  options.Check();
  const int levels = options.pyramid_levels;
  const int threads = internal::ResolveThreads(options.num_threads);
  const int flow_threads = threads >= 2 ? threads / 2 : threads;  // each of two flows at once
  // A block as the arena hands it out (smaller ones come from the heap: HugePageAllocator).
  const auto block = [](size_t bytes) -> size_t {
    return bytes < HugePageAllocator<char>::kBig ? 0 : (bytes + 4095) / 4096 * 4096;
  };
  std::vector<size_t> desc(levels), msgs(levels), cost(levels), grouped(levels), band(levels);
  for (int k = 0, w = width, h = height; k < levels; ++k, w = (w + 1) / 2, h = (h + 1) / 2) {
    const size_t p = static_cast<size_t>(w) * h, n = 2 * options.RadiusAt(k, levels) + 1;
    desc[k] = block(p * SiftImage::kDims);
    msgs[k] = BpWorkspace::kBuffers *
              block(BpWorkspace::BufferValues(p, static_cast<int>(n)) * sizeof(float));
    cost[k] = block(p * n * n * sizeof(uint16_t));
    // The nested 2×2 groupings that start a level, all alive while the coarsest is solved.
    grouped[k] = 0;
    for (int g = 0, gw = w, gh = h; g < options.GridsAt(k, levels) && gw > 1 && gh > 1; ++g) {
      gw = (gw + 1) / 2;
      gh = (gh + 1) / 2;
      grouped[k] += block(static_cast<size_t>(gw) * gh * n * n * sizeof(uint16_t));
    }
    band[k] = block(BpWorkspace::BandValues(w, static_cast<int>(n)) * sizeof(float));  // per thread
  }
  // One flow's solver over levels [first, levels): its cost buffer is sized for the largest
  // level at the start, its messages grow level by level (the smaller ones freed first). At
  // each level the nested groupings are solved first, beside the bands the threads already
  // have, then the bands grow to the level's, one thread's after the other, each old one freed
  // after the new one is made: `extra`.
  struct Solver {
    size_t cost = 0, messages = 0, extra = 0;
    size_t all() const { return cost + messages + extra; }
  };
  const auto solver = [&](int first, int solver_threads) {
    Solver s;
    size_t capacity = 0;
    for (int k = levels - 1; k >= first; --k) {
      s.cost = std::max(s.cost, cost[k]);
      s.messages = std::max(s.messages, msgs[k]);
      s.extra = std::max(s.extra, grouped[k] + solver_threads * capacity);
      if (band[k] > capacity) {
        s.extra = std::max(s.extra, solver_threads * band[k] + capacity);
        capacity = band[k];
      }
    }
    return s;
  };
  size_t pyramids = 0;
  for (int k = 0; k < levels; ++k) pyramids += 2 * desc[k];
  const bool backward = options.consistency_threshold > 0;
  const int back_level = BackLevel(options);
  size_t peak = 0;
  if (!backward) {
    peak = pyramids + solver(0, threads).all();
  } else if (back_level == 0) {
    peak = pyramids + 2 * solver(0, flow_threads).all();
  } else {
    // ComputeSiftFlow's cut flows: the pyramids (without their finest levels while the coarse
    // flows run, or ever: finest_rows), the two coarse flows, which free each pyramid level
    // once both have built their costs on it (at worst, one flow's messages at its last level
    // and the other's at the level before while the pyramids are whole), then the finest
    // level alone.
    const bool streamed = StreamsFinestLevel(options);
    const Solver fwd = solver(1, flow_threads), bwd = solver(back_level, flow_threads);
    const size_t before = back_level + 1 < levels ? msgs[back_level + 1] : msgs[back_level];
    const size_t coarse = pyramids - 2 * desc[0] + fwd.cost + bwd.cost + fwd.extra + bwd.extra +
                          std::max(fwd.messages, bwd.messages) + before;
    const size_t costing = (streamed ? 1 : 2) * desc[0] + cost[0];
    const size_t finest = cost[0] + msgs[0] + grouped[0] + band[0] * threads;
    peak = std::max({streamed ? coarse : pyramids, coarse, costing, finest});
  }
  // A margin for what the sums above leave out (the groupings' own bands).
  return peak + peak / 128;
}

SiftFlowResult ComputeSiftFlow(const cv::Mat& image1, const cv::Mat& image2, const cv::Mat& mask,
                               const SiftFlowOptions& options, Feedback* feedback,
                               const std::function<void()>& beside_pyramids) {
  options.Check();
  RIVAGE_CHECK(!image1.empty() && !image2.empty(), "SIFT Flow: empty image");
  RIVAGE_CHECK(image1.size() == image2.size(),
               "SIFT Flow: images differ in size (" + std::to_string(image1.cols) + "x" +
                   std::to_string(image1.rows) + " vs " + std::to_string(image2.cols) + "x" +
                   std::to_string(image2.rows) + ")");
  Timer timer;
  const bool backward = options.consistency_threshold > 0;
  // The two pyramids are independent jobs: with two or more cores each gets half of them.
  const int threads = internal::ResolveThreads(options.num_threads);
  const bool split = threads >= 2;
  SiftFlowOptions half = options;
  half.num_threads = split ? threads / 2 : threads;
  // The backward flow of the check ends at back_level; when that is coarser than the forward
  // flow's, the full-resolution descriptors are needed only by the forward flow's finest level,
  // which makes image 1's row by row as it reads them and image 2's again just before (below):
  // the pyramids leave them out.
  const int back_level = BackLevel(options);
  const bool keep_finest = !backward || back_level == 0;
  SiftPyramid pa, pb;
  if (beside_pyramids) {
    // The caller's work on one core, image 1's pyramid on the other, and image 2's on whichever
    // is free first: beside work that takes long (fresh memory on this project's VMs), both
    // pyramids come one after the other, beside work that takes no time, side by side.
    std::atomic<bool> second_taken{false};
    const auto second = [&] {
      if (!second_taken.exchange(true)) pb = BuildSiftPyramid(image2, half, keep_finest);
    };
    RunBoth(
        split,
        [&] {
          pa = BuildSiftPyramid(image1, half, keep_finest);
          second();
        },
        [&] {
          beside_pyramids();
          second();
        });
  } else {
    RunBoth(
        split, [&] { pa = BuildSiftPyramid(image1, half, keep_finest); },
        [&] { pb = BuildSiftPyramid(image2, half, keep_finest); });
  }
  const double sift_seconds = timer.ElapsedSeconds();
  if (feedback != nullptr) feedback->SetProgress(0.1, "dense SIFT");
  SiftFlowResult result, back;
  Feedback fwd_stage(feedback, 0.1, 1.0);
  const SiftFlowOptions& job = split ? half : options;
  if (backward) {
    // The two flows side by side, each on its own share of the cores: inside one flow, two
    // threads meet at a barrier per sweep, where OpenMP's waiting threads spin (measured: most
    // of the process's CPU time on a loaded machine). Progress goes through the forward job
    // (a Feedback listener runs on the worker's thread); the backward job only watches for a
    // cancel, so both stop at their next check (under a sanitizer the backward flow alone
    // could run for a minute after a Ctrl-C). The shore mask lives in image 1; the backward
    // flow runs unbiased.
    Feedback back_watch = feedback != nullptr ? feedback->Watch() : Feedback();
    Feedback* back_feedback = feedback != nullptr ? &back_watch : nullptr;
    if (back_level == 0) {
      RunBoth(
          split, [&] { result = SiftFlowOnPyramids(pa, pb, mask, job, 0, &fwd_stage); },
          [&] { back = SiftFlowOnPyramids(pb, pa, cv::Mat(), job, 0, back_feedback); });
    } else {
      // The backward flow ends at level back_level ≥ 1, so the forward one is cut in two: its
      // coarse levels beside the backward flow (the same sizes: they end together), then its
      // finest level alone on every core. The finest level frees image 2's full-resolution
      // descriptors once its data cost is built, and its messages then take their memory
      // (already faulted in) instead of fresh pages: less time and peak memory, the same bits.
      //
      // The peak of memory is a cost too: every fresh MB costs ~1.3 ms on this project's VMs,
      // whose host takes freed pages back (docs/benchmarks.md). The full-resolution
      // descriptors (3/4 of both pyramids) are idle from the making of the coarser levels to
      // the finest level: the pyramids leave them out (the default model: `finest_rows`) or
      // they are dropped here, and image 2's are made again (the same bytes) once the coarse
      // levels are dropped in turn; image 1's are made row by row by the data term (or again
      // beside image 2's, when they cannot be).
      const int levels = static_cast<int>(pa.levels.size());
      auto drop = [](SiftImage* level) {
        std::vector<uint8_t, HugePageAllocator<uint8_t>>().swap(level->data);
      };
      drop(&pa.levels[0]);
      drop(&pb.levels[0]);
      const double coarse_share = (std::pow(4.0, levels - 1) - 1) / (std::pow(4.0, levels) - 1);
      Feedback coarse_stage(&fwd_stage, 0.0, coarse_share);
      SiftFlowResult coarse;
      // A pyramid level goes once every flow that reads it has built its cost on it: at level
      // 1 the second flow's messages take the first's descriptors (10 MB less at the peak at
      // 704x480).
      std::mutex passing;
      std::vector<int> passed(levels, 0);
      const auto pass = [&](int k) {
        std::lock_guard<std::mutex> lock(passing);
        if (++passed[k] == (k >= back_level ? 2 : 1)) {
          drop(&pa.levels[k]);
          drop(&pb.levels[k]);
        }
      };
      RunBoth(
          split,
          [&] {
            coarse =
                SiftFlowOnPyramids(pa, pb, mask, job, 1, &coarse_stage, nullptr, nullptr, pass);
          },
          [&] {
            back = SiftFlowOnPyramids(pb, pa, cv::Mat(), job, back_level, back_feedback, nullptr,
                                      nullptr, pass);
          });
      if (feedback != nullptr) feedback->ThrowIfCancelled();
      if (pb.finest_rows != nullptr) {
        pb.levels[0] = pb.finest_rows->DescribeAll(threads);
      } else {
        RunBoth(
            split, [&] { pa.levels[0] = ComputeDenseSift(image1, half.sift, half.num_threads); },
            [&] { pb.levels[0] = ComputeDenseSift(image2, half.sift, half.num_threads); });
      }
      Feedback fine_stage(&fwd_stage, coarse_share, 1.0);
      auto release = [&](int k) {
        if (k != 0) return;
        drop(&pa.levels[0]);
        drop(&pb.levels[0]);
      };
      result = SiftFlowOnPyramids(pa, pb, mask, options, 0, &fine_stage, nullptr, &coarse, release);
    }
    if (feedback != nullptr) feedback->ThrowIfCancelled();
    const cv::Mat back_flow =
        back_level > 0 ? UpsampleFlowNearest(back.flow, image1.cols, image1.rows, 1 << back_level)
                       : back.flow;
    // The doubled coarse flow is off by up to 2^k - 1 px per component where the full one
    // would cancel: half of that on top of the threshold gives the full-resolution check's
    // shares (aloe 0.799 vs 0.803, a Symphony pair at 704x480 0.927 vs 0.915, graffiti 0.288
    // vs 0.274; without it 0.760, 0.715, 0.199).
    const float threshold =
        options.consistency_threshold + 0.5f * static_cast<float>((1 << back_level) - 1);
    result.consistency =
        ConsistencyMap(result.flow, back_flow, threshold, &result.consistent_fraction);
  } else {
    result = SiftFlowOnPyramids(pa, pb, mask, options, 0, &fwd_stage);
  }
  result.sift_seconds = sift_seconds;
  result.total_seconds = timer.ElapsedSeconds();
  if (feedback != nullptr) feedback->SetProgress(1.0, "SIFT Flow done");
  return result;
}

double SiftFlowEnergyOf(const SiftImage& a, const SiftImage& b, const cv::Mat& flow,
                        const cv::Mat& mask, const SiftFlowOptions& options) {
  RIVAGE_CHECK(flow.type() == CV_32FC2 && flow.cols == a.width && flow.rows == a.height,
               "SIFT Flow energy: flow must be CV_32FC2 of the descriptor image's size");
  const int w = a.width, h = a.height;
  std::vector<int> cu(static_cast<size_t>(w) * h), cv(cu.size()), zero(cu.size(), 0);
  for (int y = 0; y < h; ++y) {
    const cv::Vec2f* f = flow.ptr<cv::Vec2f>(y);
    for (int x = 0; x < w; ++x) {
      cu[y * w + x] = static_cast<int>(std::lround(f[x][0]));
      cv[y * w + x] = static_cast<int>(std::lround(f[x][1]));
    }
  }
  // The finest level's window centred on the flow, evaluated at its centre label: the
  // solver's data term; only the out-of-image cost (median over the windows) can differ a
  // little, the solver's windows being centred on the coarser flow instead.
  const int r = options.RadiusAt(0, options.pyramid_levels);
  std::vector<uint16_t, HugePageAllocator<uint16_t>> cost;
  const cv::Mat weights = MaskWeights(mask, w, h, options.mask_weight);
  BuildDataCost(a, nullptr, b, cu, cv, r, internal::ResolveThreads(options.num_threads),
                options.release_outside_cost, &cost);
  std::fill(zero.begin(), zero.end(), r);
  const BpProblem pb =
      LevelProblem(options, w, h, r, cost.data(), weights, cu.data(), cv.data(), options.eta);
  return DualLayerEnergy(pb, zero.data(), zero.data());
}

}  // namespace rivage::flow
