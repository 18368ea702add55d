#include "core/flow/dual_layer_bp.h"

#include "core/flow/bp_kernels.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/util/error.h"
#include "core/util/feedback.h"

namespace rivage {
namespace {

// Exhaustive minimum of the energy over every labelling (tiny problems only).
double ExhaustiveMinimum(const flow::BpProblem& pb) {
  const int p = pb.width * pb.height, n = pb.num_labels();
  std::vector<int> lu(p, 0), lv(p, 0);
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    best = std::min(best, flow::DualLayerEnergy(pb, lu.data(), lv.data()));
    int i = 0;
    for (; i < 2 * p; ++i) {  // odometer over (u labels, v labels)
      int& digit = i < p ? lu[i] : lv[i - p];
      if (++digit < n) break;
      digit = 0;
    }
    if (i == 2 * p) break;
  }
  return best;
}

// Each pixel's label pair with the lowest data cost alone.
void WinnerTakeAllLabels(const flow::BpProblem& pb, std::vector<int>* lu, std::vector<int>* lv) {
  const int p = pb.width * pb.height, n = pb.num_labels();
  lu->resize(p);
  lv->resize(p);
  for (int i = 0; i < p; ++i) {
    int best = 0;
    for (int k = 1; k < n * n; ++k) {
      if (pb.DataCost(i, k) < pb.DataCost(i, best)) best = k;
    }
    (*lu)[i] = best % n;
    (*lv)[i] = best / n;
  }
}

double WinnerTakeAll(const flow::BpProblem& pb) {
  std::vector<int> lu, lv;
  WinnerTakeAllLabels(pb, &lu, &lv);
  return flow::DualLayerEnergy(pb, lu.data(), lv.data());
}

// The straightforward reference: per-pixel winner-take-all, then iterated conditional modes
// (each node moved to its best label given its neighbours) until nothing changes.
double IcmMinimum(const flow::BpProblem& pb) {
  const int p = pb.width * pb.height, n = pb.num_labels();
  std::vector<int> lu, lv;
  WinnerTakeAllLabels(pb, &lu, &lv);
  double e = flow::DualLayerEnergy(pb, lu.data(), lv.data());
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < p; ++i) {
      for (int layer = 0; layer < 2; ++layer) {
        int& l = layer == 0 ? lu[i] : lv[i];
        int best = l;
        for (int c = 0; c < n; ++c) {
          l = c;
          const double ec = flow::DualLayerEnergy(pb, lu.data(), lv.data());
          if (ec < e - 1e-6) {
            e = ec;
            best = c;
            changed = true;
          }
        }
        l = best;
      }
    }
  }
  return e;
}

std::vector<uint16_t> RandomCosts(int pixels, int n, bool separable, uint32_t seed, float scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dist(0.0f, scale);
  std::vector<uint16_t> cost(static_cast<size_t>(pixels) * n * n);
  for (int p = 0; p < pixels; ++p) {
    std::vector<float> cu(n), cv(n);
    for (auto& c : cu) c = std::round(dist(rng));
    for (auto& c : cv) c = std::round(dist(rng));
    for (int lv = 0; lv < n; ++lv) {
      for (int lu = 0; lu < n; ++lu) {
        cost[static_cast<size_t>(lv * n + lu) * pixels + p] =
            static_cast<uint16_t>(separable ? cu[lu] + cv[lv] : std::round(dist(rng)));
      }
    }
  }
  return cost;
}

flow::BpProblem Problem(int w, int h, int radius, const std::vector<uint16_t>& cost) {
  flow::BpProblem pb;
  pb.width = w;
  pb.height = h;
  pb.radius = radius;
  pb.data_cost = cost.data();
  pb.alpha = 3.0f;
  pb.truncation = 10.0f;
  pb.eta = 0.5f;
  pb.iterations = 40;
  pb.num_threads = 1;
  return pb;
}

// On a chain with a separable data term the two layers are two trees, where min-sum BP is
// exact: it must find the exhaustive minimum.
TEST(DualLayerBp, ChainMatchesExhaustiveMinimum) {
  for (uint32_t seed = 1; seed <= 6; ++seed) {
    const std::vector<uint16_t> cost = RandomCosts(4, 5, /*separable=*/true, seed, 20.0f);
    const flow::BpProblem pb = Problem(4, 1, 2, cost);
    const flow::BpSolution sol = flow::SolveDualLayerBp(pb);
    EXPECT_NEAR(sol.energy, ExhaustiveMinimum(pb), 1e-3) << "seed " << seed;
    EXPECT_NEAR(sol.energy, flow::DualLayerEnergy(pb, sol.label_u.data(), sol.label_v.data()),
                1e-3);
  }
}

// The same with per-pixel window centres: exercises the shifted distance transform.
TEST(DualLayerBp, ChainWithMovingWindowsMatchesExhaustiveMinimum) {
  for (uint32_t seed = 11; seed <= 16; ++seed) {
    const std::vector<uint16_t> cost = RandomCosts(4, 5, true, seed, 20.0f);
    std::mt19937 rng(seed);
    std::vector<int> cu(4), cv(4);
    for (auto& c : cu) c = static_cast<int>(rng() % 9) - 4;
    for (auto& c : cv) c = static_cast<int>(rng() % 9) - 4;
    flow::BpProblem pb = Problem(4, 1, 2, cost);
    pb.centre_u = cu.data();
    pb.centre_v = cv.data();
    // A vertical chain too, for the vertical sweeps.
    flow::BpProblem column = pb;
    column.width = 1;
    column.height = 4;
    for (const flow::BpProblem* p : {&pb, &column}) {
      const flow::BpSolution sol = flow::SolveDualLayerBp(*p);
      EXPECT_NEAR(sol.energy, ExhaustiveMinimum(*p), 1e-3) << "seed " << seed;
    }
  }
}

// On loopy graphs with a coupled data term BP is not exact: it must never lose to per-pixel
// winner-take-all, beat iterated conditional modes overall and stay close to the minimum.
TEST(DualLayerBp, BeatsNaiveReferenceOnTinyGrids) {
  double bp_total = 0, icm_total = 0, exact_total = 0;
  for (uint32_t seed = 21; seed <= 30; ++seed) {
    const std::vector<uint16_t> cost = RandomCosts(4, 3, /*separable=*/false, seed, 25.0f);
    const flow::BpProblem pb = Problem(2, 2, 1, cost);
    const double bp = flow::SolveDualLayerBp(pb).energy;
    const double icm = IcmMinimum(pb);
    const double wta = WinnerTakeAll(pb);
    const double exact = ExhaustiveMinimum(pb);
    EXPECT_LE(bp, wta + 1e-3) << "seed " << seed;
    EXPECT_GE(bp, exact - 1e-3);
    bp_total += bp;
    icm_total += icm;
    exact_total += exact;
  }
  EXPECT_LE(bp_total, 1.02 * exact_total);
  EXPECT_LE(bp_total, icm_total);
}

TEST(DualLayerBp, SmoothnessFillsInAmbiguousPixels) {
  // 12×1 chain: every pixel prefers u-label 3 weakly, except a middle pixel with a stronger
  // (but isolated) preference for 0: the smoothness cost must override it.
  const int w = 12, n = 5;
  std::vector<uint16_t> cost(static_cast<size_t>(w) * n * n);
  for (int p = 0; p < w; ++p) {
    for (int lv = 0; lv < n; ++lv) {
      for (int lu = 0; lu < n; ++lu) {
        float c = (lu == 3 ? 0.0f : 4.0f) + (lv == 2 ? 0.0f : 4.0f);
        if (p == 6) c = (lu == 0 ? 0.0f : 5.0f) + (lv == 2 ? 0.0f : 4.0f);
        cost[static_cast<size_t>(lv * n + lu) * w + p] = static_cast<uint16_t>(c);
      }
    }
  }
  flow::BpProblem pb = Problem(w, 1, 2, cost);
  pb.alpha = 2.0f;
  pb.truncation = 100.0f;
  pb.eta = 0.0f;
  const flow::BpSolution sol = flow::SolveDualLayerBp(pb);
  for (int p = 0; p < w; ++p) EXPECT_EQ(sol.label_u[p], 3) << p;
}

TEST(DualLayerBp, WorkspaceReuseGivesTheSameResult) {
  const std::vector<uint16_t> big = RandomCosts(30, 5, false, 41, 30.0f);
  const std::vector<uint16_t> small = RandomCosts(6, 3, false, 42, 30.0f);
  const flow::BpProblem pa = Problem(6, 5, 2, big), pb = Problem(3, 2, 1, small);
  flow::BpWorkspace ws;
  const flow::BpSolution a1 = flow::SolveDualLayerBp(pa, nullptr, 0, 1, &ws);
  const flow::BpSolution b1 =
      flow::SolveDualLayerBp(pb, nullptr, 0, 1, &ws);  // smaller, stale data around
  const flow::BpSolution a2 = flow::SolveDualLayerBp(pa, nullptr, 0, 1, &ws);
  const flow::BpSolution b2 = flow::SolveDualLayerBp(pb);
  EXPECT_EQ(a1.label_u, a2.label_u);
  EXPECT_EQ(a1.label_v, a2.label_v);
  EXPECT_EQ(b1.label_u, b2.label_u);
  EXPECT_DOUBLE_EQ(b1.energy, b2.energy);
}

// Label planes a multiple of 4 kB plus one cache line apart, whatever the pixel count (the
// default sizes make w·h·4 bytes a multiple of 4 kB), and room for the planes after any
// buffer's offset.
TEST(DualLayerBp, PlaneStrideKeepsPlanesInDifferentCacheSets) {
  for (size_t pixels : {size_t{1}, size_t{300}, size_t{1024}, size_t{76800}, size_t{337920}}) {
    const size_t stride = flow::BpPlaneStride(pixels);
    EXPECT_GE(stride, pixels);
    EXPECT_EQ(stride * sizeof(float) % 4096, 64u) << pixels;
    for (int n : {5, 21}) {
      EXPECT_GE(flow::BpWorkspace::BufferValues(pixels, n), n * stride + 63 * 16) << pixels;
    }
  }
}

// DualLayerEnergy (a kernel per instruction set, rows on threads) is the definition summed
// term by term: centres, weights and a cap, widths around the lanes' multiples (1 to 33
// columns), levels large enough to be cut among threads.
TEST(DualLayerBp, EnergyOfEveryBuildIsTheDefinitionsSum) {
  std::mt19937 rng(91);
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{
           {1, 1}, {1, 9}, {7, 3}, {16, 5}, {17, 4}, {33, 6}, {160, 130}}) {
    const int pixels = w * h, radius = 2, n = 5;
    const std::vector<uint16_t> cost = RandomCosts(pixels, n, false, 92 + w, 60.0f);
    std::vector<int> cu(pixels), cv(pixels), lu(pixels), lv(pixels);
    std::vector<float> weight(pixels);
    for (int p = 0; p < pixels; ++p) {
      cu[p] = static_cast<int>(rng() % 9) - 4;
      cv[p] = static_cast<int>(rng() % 5) - 2;
      lu[p] = static_cast<int>(rng() % n);
      lv[p] = static_cast<int>(rng() % n);
      weight[p] = 0.5f + static_cast<float>(rng() % 64) / 64.0f;
    }
    for (bool weighted : {false, true}) {
      flow::BpProblem pb = Problem(w, h, radius, cost);
      pb.centre_u = cu.data();
      pb.centre_v = cv.data();
      pb.eta = 1.275f;
      pb.alpha = 510.0f;
      pb.truncation = 1700.0f;
      if (weighted) {
        pb.data_weight = weight.data();
        pb.data_cap = 41.0f;
      }
      double expected = 0;
      auto disp_u = [&](int p) { return cu[p] + lu[p] - radius; };
      auto disp_v = [&](int p) { return cv[p] + lv[p] - radius; };
      auto smooth = [&](int a, int b) {
        return std::min(pb.alpha * static_cast<float>(std::abs(a - b)), pb.truncation);
      };
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const int p = y * w + x;
          expected += pb.DataCost(p, lv[p] * n + lu[p]);
          expected += pb.eta * static_cast<float>(std::abs(disp_u(p)) + std::abs(disp_v(p)));
          if (x + 1 < w)
            expected += smooth(disp_u(p), disp_u(p + 1)) + smooth(disp_v(p), disp_v(p + 1));
          if (y + 1 < h)
            expected += smooth(disp_u(p), disp_u(p + w)) + smooth(disp_v(p), disp_v(p + w));
        }
      }
      for (const flow::bp_kernels::Kernels* k : flow::bp_kernels::RunnableKernels()) {
        pb.kernels = k;
        for (int threads : {1, 2}) {
          pb.num_threads = threads;
          EXPECT_EQ(flow::DualLayerEnergy(pb, lu.data(), lv.data()), expected)
              << k->name << " " << w << "x" << h << " weighted " << weighted;
        }
      }
    }
  }
}

// The portable, SSE2, AVX2 and AVX-512 kernels (those this CPU runs), on one thread or two,
// must give the same bits: windows that
// move per pixel (shifted distance transforms), rows that are not a multiple of the lanes, label
// counts with a compiled kernel (7) and without one (15), plain and weighted, capped data.
TEST(DualLayerBp, InstructionSetsAndThreadsAgreeBitForBit) {
  struct Case {
    int w, h, radius;
  };
  for (const Case c : {Case{61, 47, 3}, Case{19, 13, 7}}) {
    const int pixels = c.w * c.h, n = 2 * c.radius + 1;
    const std::vector<uint16_t> cost = RandomCosts(pixels, n, false, 77, 40.0f);
    std::mt19937 rng(78);
    std::vector<int> cu(pixels), cv(pixels);
    for (int p = 0; p < pixels; ++p) {  // smooth-ish centres with steps, as an upsampled flow
      cu[p] = static_cast<int>((p % c.w) / 9 + rng() % 2) - 2;
      cv[p] = static_cast<int>((p / c.w) / 7 + rng() % 2) - 2;
    }
    flow::BpProblem pb = Problem(c.w, c.h, c.radius, cost);
    pb.centre_u = cu.data();
    pb.centre_v = cv.data();
    pb.iterations = 12;
    // The second case weights and caps the data term (the shore mask's path).
    std::vector<float> weight(pixels);
    for (auto& wt : weight) wt = 1.0f + static_cast<float>(rng() % 64) / 128.0f;
    if (c.radius == 7) {
      pb.data_weight = weight.data();
      pb.data_cap = 33.5f;
    }
    pb.kernels = &flow::bp_kernels::PortableKernels();
    const flow::BpSolution reference = flow::SolveDualLayerBp(pb);
    EXPECT_LT(reference.energy, WinnerTakeAll(pb));
    std::vector<std::pair<const flow::bp_kernels::Kernels*, int>> runs = {
        {&flow::bp_kernels::PortableKernels(), 2}};
    for (const flow::bp_kernels::Kernels* k : flow::bp_kernels::RunnableKernels()) {
      if (k == &flow::bp_kernels::PortableKernels()) continue;
      runs.push_back({k, 1});
      runs.push_back({k, 2});
    }
    for (const auto& [kernels, threads] : runs) {
      pb.kernels = kernels;
      pb.num_threads = threads;
      const flow::BpSolution sol = flow::SolveDualLayerBp(pb);
      EXPECT_EQ(sol.label_u, reference.label_u) << kernels->name << " x" << threads;
      EXPECT_EQ(sol.label_v, reference.label_v) << kernels->name << " x" << threads;
      EXPECT_EQ(sol.energy_per_iteration, reference.energy_per_iteration) << kernels->name;
    }
  }
}

// Every build's descriptor SADs and block transposes equal the plain loops, including rows
// and blocks that are not a multiple of the lanes (the portable build has no intrinsic).
TEST(DualLayerBp, DistancesAndTransposesOfEveryBuildMatchPlainLoops) {
  std::mt19937 rng(5);
  std::vector<unsigned char> a(128), b(128 * 37);
  for (auto& x : a) x = static_cast<unsigned char>(rng() % 256);
  for (auto& x : b) x = static_cast<unsigned char>(rng() % 256);
  std::vector<unsigned short> expected(37);
  for (int k = 0; k < 37; ++k) {
    for (int i = 0; i < 128; ++i) expected[k] += std::abs(a[i] - b[k * 128 + i]);
  }
  const int w = 29, h = 19;
  std::vector<float> src(w * h);
  for (auto& x : src) x = static_cast<float>(rng() % 1000) / 7.0f;
  for (const flow::bp_kernels::Kernels* k : flow::bp_kernels::RunnableKernels()) {
    std::vector<unsigned short> out(37 * 2, 9);
    k->distances({a.data(), b.data(), 37, out.data(), 2});
    for (int i = 0; i < 37; ++i) EXPECT_EQ(out[i * 2], expected[i]) << k->name << " " << i;
    // The largest distance, 128 · 255, in every position of a group of four and the tail.
    const std::vector<unsigned char> white(128, 255), black(128 * 7, 0);
    std::vector<unsigned short> far(7, 0);
    k->distances({white.data(), black.data(), 7, far.data(), 1});
    EXPECT_EQ(far, std::vector<unsigned short>(7, 32640)) << k->name;
    std::vector<float> dst(w * h, -1);
    k->transpose(src.data(), w, h, w, dst.data(), h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) ASSERT_EQ(dst[x * h + y], src[y * w + x]) << k->name;
    }
  }
  EXPECT_STREQ(flow::bp_kernels::RunnableKernels().front()->name, "portable");
}

// Every build's grouped data term row and message spreading equal the plain loops: odd and
// even fine widths around the lanes' multiples, one or two fine rows, weights and a cap or
// none, sums whose rounding clamps at 65535; the spreading in place, as the multigrid start
// does it.
TEST(DualLayerBp, GroupingAndSpreadingOfEveryBuildMatchPlainLoops) {
  std::mt19937 rng(17);
  for (int fine_width : {1, 2, 7, 31, 32, 33, 67, 130}) {
    const int width = (fine_width + 1) / 2;
    std::vector<unsigned short> row0(fine_width), row1(fine_width);
    std::vector<float> weight0(fine_width), weight1(fine_width), group(width);
    for (int i = 0; i < fine_width; ++i) {
      row0[i] = static_cast<unsigned short>(rng() % 4 == 0 ? 65000 : rng() % 3000);
      row1[i] = static_cast<unsigned short>(rng() % 3000);
      weight0[i] = 0.25f + static_cast<float>(rng() % 100) / 37.0f;
      weight1[i] = 0.25f + static_cast<float>(rng() % 100) / 37.0f;
    }
    for (int x = 0; x < width; ++x) group[x] = 0.5f + static_cast<float>(rng() % 50) / 13.0f;
    for (int variant = 0; variant < 4; ++variant) {
      const bool two_rows = variant % 2 == 1, weighted = variant >= 2;
      const float cap = weighted ? 2100.5f : std::numeric_limits<float>::infinity();
      std::vector<unsigned short> expected(width);
      auto term = [&](const std::vector<unsigned short>& r, const std::vector<float>& wt, int q) {
        const float c = std::min(static_cast<float>(r[q]), cap);
        return weighted ? wt[q] * c : c;
      };
      for (int x = 0; x < width; ++x) {
        const int q = 2 * x;
        float sum = 0.0f;
        sum += term(row0, weight0, q);
        if (q + 1 < fine_width) sum += term(row0, weight0, q + 1);
        if (two_rows) {
          sum += term(row1, weight1, q);
          if (q + 1 < fine_width) sum += term(row1, weight1, q + 1);
        }
        expected[x] =
            static_cast<unsigned short>(std::min(65535.0f, std::floor(sum / group[x] + 0.5f)));
      }
      for (const flow::bp_kernels::Kernels* k : flow::bp_kernels::RunnableKernels()) {
        flow::bp_kernels::GroupArgs a;
        a.row0 = row0.data();
        a.row1 = two_rows ? row1.data() : nullptr;
        a.weight0 = weighted ? weight0.data() : nullptr;
        a.weight1 = weighted && two_rows ? weight1.data() : nullptr;
        a.cap = cap;
        a.fine_width = fine_width;
        a.width = width;
        a.group_weight = group.data();
        std::vector<unsigned short> out(width, 7);
        a.out = out.data();
        k->group_row(a);
        EXPECT_EQ(out, expected) << k->name << " fine width " << fine_width << " variant "
                                 << variant;
      }
    }
    // Spreading a row of `width` values to fine_width values, from `offset` values before
    // the output in the same buffer (0: exactly in place).
    for (int offset : {0, 1, 5, 40}) {
      std::vector<float> start(offset + fine_width + 3);
      for (auto& v : start) v = static_cast<float>(rng() % 1000) / 8.0f;
      std::vector<float> expected = start;
      for (int x = fine_width - 1; x >= 0; --x) expected[offset + x] = expected[x / 2];
      for (const flow::bp_kernels::Kernels* k : flow::bp_kernels::RunnableKernels()) {
        std::vector<float> buffer = start;
        k->spread_row(buffer.data(), buffer.data() + offset, fine_width);
        EXPECT_EQ(buffer, expected)
            << k->name << " fine width " << fine_width << " offset " << offset;
      }
    }
  }
}

// Levels large enough for the threaded energy sum and grouping of the multigrid start: one
// thread and two give the same bits, with and without mask weights.
TEST(DualLayerBp, MultigridOnLargeLevelsAgreesAcrossThreads) {
  const int w = 400, h = 260, radius = 2, pixels = w * h;
  const std::vector<uint16_t> cost = RandomCosts(pixels, 2 * radius + 1, false, 91, 60.0f);
  std::vector<float> weight(pixels);
  std::mt19937 rng(92);
  for (auto& wt : weight) wt = rng() % 3 == 0 ? 1.5f : 1.0f;
  for (const bool weighted : {false, true}) {
    flow::BpProblem pb = Problem(w, h, radius, cost);
    if (weighted) pb.data_weight = weight.data();
    pb.iterations = 4;
    pb.grids = 2;
    pb.num_threads = 1;
    const flow::BpSolution one = flow::SolveDualLayerBp(pb);
    pb.num_threads = 2;
    const flow::BpSolution two = flow::SolveDualLayerBp(pb);
    EXPECT_EQ(one.label_u, two.label_u) << weighted;
    EXPECT_EQ(one.label_v, two.label_v) << weighted;
    EXPECT_EQ(one.energy_per_iteration, two.energy_per_iteration) << weighted;
    pb.num_threads = 1;
    const double e1 = flow::DualLayerEnergy(pb, one.label_u.data(), one.label_v.data());
    pb.num_threads = 2;
    EXPECT_EQ(flow::DualLayerEnergy(pb, one.label_u.data(), one.label_v.data()), e1);
    EXPECT_EQ(e1, one.energy);
  }
}

// With no iteration the labels are each pixel's own best: argmin of D + η(|u| + |v|).
TEST(DualLayerBp, ZeroIterationsDecodeEachPixelAlone) {
  const int w = 9, h = 5, radius = 2, n = 2 * radius + 1;
  const std::vector<uint16_t> cost = RandomCosts(w * h, n, false, 21, 30.0f);
  flow::BpProblem pb = Problem(w, h, radius, cost);
  pb.iterations = 0;
  const flow::BpSolution sol = flow::SolveDualLayerBp(pb);
  for (int p = 0; p < w * h; ++p) {
    double best = 1e30;
    int bu = -1, bv = -1;
    for (int lv = 0; lv < n; ++lv) {
      for (int lu = 0; lu < n; ++lu) {
        const double e =
            pb.DataCost(p, lv * n + lu) + pb.eta * (std::abs(lu - radius) + std::abs(lv - radius));
        if (e < best) {
          best = e;
          bu = lu;
          bv = lv;
        }
      }
    }
    EXPECT_EQ(sol.label_u[p], bu) << p;
    EXPECT_EQ(sol.label_v[p], bv) << p;
  }
  EXPECT_EQ(sol.iterations_run, 0);
}

TEST(DualLayerBp, CancelThrows) {
  const std::vector<uint16_t> cost = RandomCosts(16, 5, false, 5, 10.0f);
  const flow::BpProblem pb = Problem(4, 4, 2, cost);
  Feedback feedback;
  feedback.Cancel();
  Feedback stage(&feedback, 0, 1);
  EXPECT_THROW(flow::SolveDualLayerBp(pb, &stage), Cancelled);
  flow::BpProblem bad = pb;
  bad.data_cost = nullptr;
  EXPECT_THROW(flow::SolveDualLayerBp(bad), Error);
}

}  // namespace
}  // namespace rivage
