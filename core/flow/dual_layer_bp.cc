#include "core/flow/dual_layer_bp.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/flow/bp_kernels.h"
#include "core/flow/huge_page_allocator.h"
#include "core/flow/parallel.h"
#include "core/util/error.h"
#include "core/util/feedback.h"

namespace rivage::flow {
namespace {

constexpr int kMaxLabels = 161;  // radius 80

using Buffer = std::vector<float, HugePageAllocator<float>>;

constexpr size_t kLine = 16;   // floats per cache line
constexpr int kBandRows = 32;  // rows of a band of the horizontal sweep

// Where planes of n labels start in the j-th of several arrays: a cache line further on per
// plane of the arrays before it (modulo 4 kB), so that no two of them share an L1 set.
size_t ArrayOffset(int j, int n) { return kLine * ((static_cast<size_t>(j) * n) % 64); }

// Min-sum dual-layer BP on label planes. The per-pixel maths are the kernels'
// (bp_kernels.h); this class owns the buffers, the order of the updates and the threads.
// A horizontal sweep runs as a vertical one on transposed planes, so every kernel's lanes
// run over pixels that lie side by side in memory.
class DualLayerSolver {
 public:
  // started: StartFromGrouped() will overwrite every message, so none is zeroed here (and
  // the buffers keep what the grouped solve left in them).
  DualLayerSolver(const BpProblem& pb, BpWorkspace* ws, bool started = false)
      : pb_(pb),
        k_(pb.kernels != nullptr ? *pb.kernels : bp_kernels::BestKernels()),
        n_(pb.num_labels()),
        w_(pb.width),
        h_(pb.height),
        p_(static_cast<size_t>(w_) * h_),
        s_(BpPlaneStride(p_)),
        bs_(BpPlaneStride(static_cast<size_t>(kBand) * w_)),
        ws_(ws != nullptr ? ws : &own_) {
    threads_ = internal::ResolveThreads(pb.num_threads);
    // Thread start-up costs more than a small image's sweep.
    if (static_cast<long>(p_) * n_ < 20000) threads_ = 1;
    const size_t size = BpWorkspace::BufferValues(p_, n_);
    for (int layer = 0; layer < 2; ++layer) {
      for (int axis = 0; axis < 2; ++axis) {
        const int j = layer * 2 + axis;
        Buffer& buffer = ws_->buffers[j];
        // Read before they are first written: v's sums (the first cross message reads them),
        // u's vertical one (u's first horizontal sweep reads it) and, with no iteration at
        // all, u's horizontal one too (the decode reads it).
        if (!started && (layer == 1 || axis == kVertical || pb.iterations <= 0)) {
          buffer.assign(size, 0.0f);
        } else {
          buffer.resize(size);
        }
        sum_[layer][axis] = buffer.data() + ArrayOffset(j, n_);
      }
      // The problem's centres are read in place (all zero where it has none).
      const int* c = layer == 0 ? pb.centre_u : pb.centre_v;
      if (c == nullptr) {
        if (zero_centres_.empty()) zero_centres_.assign(p_, 0);
        c = zero_centres_.data();
      }
      centre_[layer] = c;
      centre_t_[layer].resize(p_);
      for (int y = 0; y < h_; ++y) {
        for (int x = 0; x < w_; ++x) {
          centre_t_[layer][static_cast<size_t>(x) * h_ + y] = c[static_cast<size_t>(y) * w_ + x];
        }
      }
    }
    // One cross buffer serves both layers: each layer's is consumed by its own sweeps before
    // the other layer's is computed.
    ws_->buffers[4].resize(size);
    cross_ = ws_->buffers[4].data() + ArrayOffset(4, n_);
    ws_->bands.resize(threads_);
    ws_->chain.resize(static_cast<size_t>(n_) * ChainPlane());
  }

  // Starts from the messages of the 2×2-grouped problem (BpProblem::grids), solved in this
  // solver's own workspace just before (its cw-wide planes fill the start of each buffer):
  // each pixel takes its group's summed messages, in place, from the last value down, so that
  // no group's message is overwritten before its last pixel has read it (a pixel's value lies
  // at or after its group's, since the grouped planes' stride is no larger). A group on the
  // image's edge received nothing from beyond it, nor do its pixels there: the sums need no
  // edge of their own. Solving the grouped problem in the same memory spares the fresh pages
  // of a workspace of its own.
  void StartFromGrouped(int cw) {
    const size_t cs = BpPlaneStride(static_cast<size_t>(cw) * ((h_ + 1) / 2));
    // The four buffers are independent: dealt out to the threads (at 704x480 the copy is
    // 6.8 M values, ~5 ms on one core).
    const int jobs = std::min(threads_, 4);
    internal::ParallelFor(jobs, [&](int chunk) {
      for (int buf = chunk; buf < 4; buf += jobs) {
        float* buffer = sum_[buf / 2][buf % 2];
        for (int l = n_ - 1; l >= 0; --l) {
          for (int y = h_ - 1; y >= 0; --y) {
            const float* s = buffer + l * cs + static_cast<size_t>(y / 2) * cw;
            k_.spread_row(s, buffer + l * s_ + static_cast<size_t>(y) * w_, w_);
          }
        }
      }
    });
  }

  BpSolution Solve(Feedback* stage, double begin, double end) {
    BpSolution best;
    best.energy = std::numeric_limits<double>::infinity();
    std::vector<int> lu(p_), lv(p_);
    // Seed the u layer with the data term seen through an uninformed v layer, so the first
    // sweeps already carry the data.
    UpdateCross(/*to_layer=*/0);
    int since_improvement = 0;
    for (int it = 0; it < pb_.iterations; ++it) {
      if (stage != nullptr) stage->ThrowIfCancelled();
      for (int layer = 0; layer < 2; ++layer) {
        SweepHorizontal(layer);
        // Also sends the cross message to the other layer; the last one of an iteration also
        // decodes the labels.
        SweepVertical(layer, layer == 1 ? lu.data() : nullptr, layer == 1 ? lv.data() : nullptr);
      }
      const double e = DualLayerEnergy(pb_, lu.data(), lv.data());
      best.energy_per_iteration.push_back(e);
      best.iterations_run = it + 1;
      if (e < best.energy - pb_.tolerance * std::abs(best.energy)) {
        since_improvement = 0;
      } else {
        ++since_improvement;
      }
      if (e < best.energy) {
        best.energy = e;
        best.label_u = lu;
        best.label_v = lv;
      }
      if (stage != nullptr) stage->SetProgress(begin + (end - begin) * (it + 1) / pb_.iterations);
      if (pb_.patience > 0 && since_improvement >= pb_.patience) break;
    }
    if (best.label_u.empty()) {  // zero iterations: decode the data term alone
      Decode(lu.data(), lv.data());
      best.energy = DualLayerEnergy(pb_, lu.data(), lv.data());
      best.label_u = lu;
      best.label_v = lv;
    }
    return best;
  }

 private:
  enum Axis { kHorizontal = 0, kVertical = 1 };
  // Values from one plane of ws_->chain to the next: a row of the vertical sweep.
  size_t ChainPlane() const {
    return (static_cast<size_t>(w_) + kLine - 1) / kLine * kLine + kLine;
  }

  // Runs f(begin, end) over [0, count) cut into at most `threads_` chunks whose starts are
  // multiples of `align` (whole SIMD loads) and that are at least `align` long (so a ragged
  // end can overlap its own chunk's previous group, see ForGroups).
  template <typename F>
  void ForChunks(size_t count, size_t align, F&& f) const {
    const int chunks =
        static_cast<int>(std::max<size_t>(1, std::min<size_t>(threads_, count / align)));
    internal::ParallelFor(chunks, [&](int k) {
      const size_t b = count * k / chunks / align * align;
      const size_t e = k + 1 == chunks ? count : count * (k + 1) / chunks / align * align;
      if (b < e) f(b, e);
    });
  }

  // The fields every kernel call shares.
  template <typename Args>
  Args KernelArgs() const {
    Args a;
    a.n = n_;
    a.plane = s_;
    a.eta = pb_.eta;
    a.radius = pb_.radius;
    return a;
  }
  bp_kernels::SweepArgs SweepArgsFor(int width, int height, size_t plane) const {
    bp_kernels::SweepArgs a;
    a.n = n_;
    a.alpha = pb_.alpha;
    a.truncation = pb_.truncation;
    a.width = width;
    a.height = height;
    a.plane = plane;
    return a;
  }

  // Along the rows, in bands of kBand rows: the band's beliefs (η term + cross + vertical
  // sum) are transposed, swept as columns, and the horizontal sum transposed back. The band
  // stays in cache.
  void SweepHorizontal(int layer) {
    const int bands = (h_ + kBand - 1) / kBand;
    const size_t band_values = BpWorkspace::BandValues(w_, n_);
    for (auto& band : ws_->bands) {
      // Exactly the size asked for (resize would grow it geometrically), the old one freed
      // after the new one is made (what SiftFlowArenaPeak counts); its values are scratch.
      if (band.capacity() < band_values) {
        Buffer larger;
        larger.reserve(band_values);
        band.swap(larger);
      }
      band.resize(band_values);
    }
    // Chunk k sweeps bands [bands·k / threads_, bands·(k + 1) / threads_) in its own buffer.
    internal::ParallelFor(threads_, [&](int k) {
      for (int b = bands * k / threads_; b < bands * (k + 1) / threads_; ++b)
        SweepBand(layer, b, k);
    });
  }

  // Band b (rows [kBand·b, kBand·(b + 1))) of SweepHorizontal in buffer ws_->bands[chunk]:
  // three arrays of n planes bs_ apart (BandArray) and the sweep's chain, n planes of kBand.
  void SweepBand(int layer, int b, int chunk) {
    float* band = ws_->bands[chunk].data();
    float* belief = band + BandArray(0);
    float* belief_t = band + BandArray(1);
    float* sum_t = band + BandArray(2);
    float* chain = band + BandArray(3);
    const size_t plane = bs_;
    const int y0 = b * kBand, rows = std::min(kBand, h_ - y0);
    const size_t pixels = static_cast<size_t>(rows) * w_, p0 = static_cast<size_t>(y0) * w_;

    auto ba = KernelArgs<bp_kernels::BeliefArgs>();
    ba.centre = centre_[layer];
    ba.in[0] = cross_;
    ba.in[1] = sum_[layer][kVertical];
    ba.num_in = 2;
    ba.out = belief;
    ba.out_plane = plane;
    ba.out_origin = p0;
    k_.belief(ba, p0, p0 + pixels);
    for (int l = 0; l < n_; ++l) {
      k_.transpose(belief + l * plane, w_, rows, w_, belief_t + l * plane, rows);
    }

    bp_kernels::SweepArgs sa = SweepArgsFor(rows, w_, plane);
    sa.base = belief_t;
    sa.centre = centre_t_[layer].data() + y0;
    sa.centre_stride = h_;
    sa.sum = sum_t;
    sa.chain = chain;
    sa.chain_plane = kBand;
    k_.sweep(sa, 0, rows);
    for (int l = 0; l < n_; ++l) {
      k_.transpose(sum_t + l * plane, rows, w_, rows, sum_[layer][kHorizontal] + l * s_ + p0, w_);
    }
  }

  // Down then up each column, the beliefs (η term + cross + horizontal sum) computed on
  // the fly; columns split among threads. Each row's cross message to the other layer is
  // computed as soon as the up pass leaves the row (and decoded with lu/lv).
  void SweepVertical(int layer, int* lu, int* lv) {
    const bp_kernels::CrossArgs cross = CrossTo(1 - layer, lu, lv);
    bp_kernels::SweepArgs a = SweepArgsFor(w_, h_, s_);
    a.parts[0] = cross_;
    a.parts[1] = sum_[layer][kHorizontal];
    a.eta = pb_.eta;
    a.radius = pb_.radius;
    a.centre = centre_[layer];
    a.centre_stride = w_;
    a.sum = sum_[layer][kVertical];
    a.chain = ws_->chain.data();
    a.chain_plane = ChainPlane();
    a.cross = &cross;
    ForChunks(w_, k_.lanes,
              [&](size_t b, size_t e) { k_.sweep(a, static_cast<int>(b), static_cast<int>(e)); });
  }

  // Message from the other layer into `to_layer` through the data term: n² mins per pixel.
  // With lu/lv (to_layer 0 only), also decodes the labels in the same pass.
  bp_kernels::CrossArgs CrossTo(int to_layer, int* lu = nullptr, int* lv = nullptr) const {
    const int from = 1 - to_layer;
    auto a = KernelArgs<bp_kernels::CrossArgs>();
    a.data = {pb_.data_cost, p_, pb_.data_weight,
              pb_.data_cap > 0 ? pb_.data_cap : std::numeric_limits<float>::infinity()};
    a.centre = centre_[from];
    for (int axis = 0; axis < 2; ++axis) a.spatial[axis] = sum_[from][axis];
    a.to_v = to_layer == 1;
    a.out = cross_;
    if (lu != nullptr) {
      a.u_centre = centre_[0];
      for (int axis = 0; axis < 2; ++axis) a.u_spatial[axis] = sum_[0][axis];
      a.label_u = lu;
      a.label_v = lv;
    }
    return a;
  }

  void UpdateCross(int to_layer) {
    const bp_kernels::CrossArgs a = CrossTo(to_layer);
    ForChunks(p_, k_.lanes, [&](size_t b, size_t e) { k_.cross(a, b, e); });
  }

  // Joint decision per pixel: argmin over (l_u, l_v) of D + both layers' spatial beliefs, as
  // the v → u message computes it (its own output is not used).
  void Decode(int* lu, int* lv) {
    const bp_kernels::CrossArgs a = CrossTo(0, lu, lv);
    ForChunks(p_, k_.lanes, [&](size_t b, size_t e) { k_.cross(a, b, e); });
  }

  const BpProblem& pb_;
  const bp_kernels::Kernels& k_;
  const int n_;
  const int w_, h_;
  const size_t p_;
  const size_t s_;   // label planes of the messages: BpPlaneStride(p_) apart
  const size_t bs_;  // ...and of the horizontal sweep's bands
  int threads_ = 1;
  BpWorkspace own_;  // used when the caller gives no workspace
  BpWorkspace* ws_;
  // [layer][axis]: the sum of the two messages a node receives along the axis, in ws_->buffers.
  float* sum_[2][2];
  float* cross_;  // message received by the layer being swept from the other one

  static constexpr int kBand = kBandRows;
  size_t BandArray(int i) const { return i * n_ * bs_ + ArrayOffset(i, n_); }
  const int* centre_[2];
  std::vector<int> zero_centres_;
  std::vector<int> centre_t_[2];  // transposed, for the horizontal sweep
};

// The problem on 2×2 groups of pixels (BpProblem::grids) and the memory it points to.
struct GroupedProblem {
  BpProblem pb;
  std::vector<uint16_t, HugePageAllocator<uint16_t>> cost;
  std::vector<float> weight;
  std::vector<int> centre_u, centre_v;
};

void GroupProblem(const BpProblem& f, GroupedProblem* g) {
  const int w = (f.width + 1) / 2, h = (f.height + 1) / 2, n = f.num_labels();
  const size_t plane = static_cast<size_t>(w) * h,
               fine_plane = static_cast<size_t>(f.width) * f.height;
  g->weight.assign(plane, 0.0f);
  g->centre_u.assign(plane, 0);
  g->centre_v.assign(plane, 0);
  // The fine pixels of group (x, y): (2x + j, 2y + i) for i, j in {0, 1} inside the image (2,
  // 3 or 4 of them at odd edges), always visited in this order.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y) * w + x;
      int count = 0, su = 0, sv = 0;
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
          const int fy = 2 * y + i, fx = 2 * x + j;
          if (fy >= f.height || fx >= f.width) continue;
          const size_t q = static_cast<size_t>(fy) * f.width + fx;
          g->weight[p] += f.data_weight != nullptr ? f.data_weight[q] : 1.0f;
          su += f.centre_u != nullptr ? f.centre_u[q] : 0;
          sv += f.centre_v != nullptr ? f.centre_v[q] : 0;
          ++count;
        }
      }
      g->centre_u[p] = su / count;
      g->centre_v[p] = sv / count;
    }
  }
  const int nn = n * n;
  g->cost.resize(plane * nn);
  const bp_kernels::Kernels& kernels =
      f.kernels != nullptr ? *f.kernels : bp_kernels::BestKernels();
  const float* fw = f.data_weight;
  const int threads =
      plane * nn >= 200000 ? std::min(internal::ResolveThreads(f.num_threads), nn) : 1;
  // D of a fine pixel as BpProblem::DataCost computes it, summed over the group (GroupArgs).
  auto group = [&](int k) {
    const uint16_t* src = f.data_cost + static_cast<size_t>(k) * fine_plane;
    bp_kernels::GroupArgs a;
    a.cap = f.data_cap > 0 ? f.data_cap : std::numeric_limits<float>::infinity();
    a.fine_width = f.width;
    a.width = w;
    for (int y = 0; y < h; ++y) {
      const size_t r0 = static_cast<size_t>(2 * y) * f.width;
      const bool two_rows = 2 * y + 1 < f.height;
      a.row0 = src + r0;
      a.row1 = two_rows ? src + r0 + f.width : nullptr;
      a.weight0 = fw != nullptr ? fw + r0 : nullptr;
      a.weight1 = fw != nullptr && two_rows ? fw + r0 + f.width : nullptr;
      a.group_weight = g->weight.data() + static_cast<size_t>(y) * w;
      a.out = g->cost.data() + static_cast<size_t>(k) * plane + static_cast<size_t>(y) * w;
      kernels.group_row(a);
    }
  };
  // Label pairs [nn·t / threads, nn·(t + 1) / threads) per chunk t.
  internal::ParallelFor(threads, [&](int t) {
    for (int k = nn * t / threads; k < nn * (t + 1) / threads; ++k) group(k);
  });
  BpProblem& c = g->pb;
  c = f;
  c.width = w;
  c.height = h;
  c.data_cost = g->cost.data();
  c.data_weight = g->weight.data();
  c.data_cap = 0.0f;
  c.centre_u = g->centre_u.data();
  c.centre_v = g->centre_v.data();
  c.eta = f.eta / 2;
  c.iterations = f.grid_iterations;
  c.grids = f.grids - 1;
}

}  // namespace

size_t BpPlaneStride(size_t pixels) { return (pixels + 1023) / 1024 * 1024 + kLine; }

size_t BpWorkspace::BufferValues(size_t pixels, int num_labels) {
  return 64 * kLine + num_labels * BpPlaneStride(pixels);  // ArrayOffset is below 64 lines
}

size_t BpWorkspace::BandValues(int width, int num_labels) {
  // Three arrays of kBandRows rows and a chain of kBandRows (DualLayerSolver::SweepBand).
  return 64 * kLine + 3 * num_labels * BpPlaneStride(kBandRows * static_cast<size_t>(width)) +
         static_cast<size_t>(num_labels) * kBandRows;
}

BpSolution SolveDualLayerBp(const BpProblem& pb, Feedback* stage, double begin, double end,
                            BpWorkspace* ws) {
  RIVAGE_CHECK(pb.width > 0 && pb.height > 0, "dual-layer BP: empty problem");
  RIVAGE_CHECK(pb.radius >= 0 && pb.num_labels() <= kMaxLabels,
               "dual-layer BP: search radius must be in [0, 80]");
  RIVAGE_CHECK(pb.data_cost != nullptr, "dual-layer BP: no data cost");
  RIVAGE_CHECK(pb.alpha >= 0 && pb.truncation >= 0 && pb.eta >= 0,
               "dual-layer BP: alpha, d and eta must be >= 0");
  RIVAGE_CHECK(pb.data_cap >= 0, "dual-layer BP: the data cap must be >= 0");
  RIVAGE_CHECK(pb.grids >= 0 && pb.grid_iterations >= 0,
               "dual-layer BP: grids and grid_iterations must be >= 0");
  const bool grouped = pb.grids > 0 && pb.width > 1 && pb.height > 1;
  if (!grouped) {
    DualLayerSolver solver(pb, ws);
    return solver.Solve(stage, begin, end);
  }
  BpWorkspace own;
  BpWorkspace* shared = ws != nullptr ? ws : &own;
  {
    GroupedProblem g;
    GroupProblem(pb, &g);
    // In the same workspace (StartFromGrouped). Cancellation only: its share of the time is
    // small.
    SolveDualLayerBp(g.pb, stage, begin, begin, shared);
  }
  DualLayerSolver solver(pb, shared, /*started=*/true);  // keeps the buffers' contents
  solver.StartFromGrouped((pb.width + 1) / 2);
  return solver.Solve(stage, begin, end);
}

float BpProblem::DataCost(size_t p, int k) const {
  float c = data_cost[static_cast<size_t>(k) * width * height + p];
  if (data_cap > 0) c = std::min(c, data_cap);
  return data_weight != nullptr ? data_weight[p] * c : c;
}

double DualLayerEnergy(const BpProblem& pb, const int* lu, const int* lv) {
  const int w = pb.width, h = pb.height;
  const size_t plane = static_cast<size_t>(w) * h;
  bp_kernels::EnergyArgs a;
  a.width = w;
  a.height = h;
  a.n = pb.num_labels();
  a.radius = pb.radius;
  a.data = {pb.data_cost, plane, pb.data_weight,
            pb.data_cap > 0 ? pb.data_cap : std::numeric_limits<float>::infinity()};
  a.centre_u = pb.centre_u;
  a.centre_v = pb.centre_v;
  a.label_u = lu;
  a.label_v = lv;
  a.eta = pb.eta;
  a.alpha = pb.alpha;
  a.truncation = pb.truncation;
  const bp_kernels::Kernels& k = pb.kernels != nullptr ? *pb.kernels : bp_kernels::BestKernels();
  // Every term is a float and, for the energies SIFT Flow meets, every partial sum is exact in
  // double, so any grouping of the sum (the kernel's lanes, then row chunks on threads) gives
  // the plain sum's value. A pass over the level per BP iteration: on the threads but for small
  // levels (the pool's fork and join cost microseconds; 320x240 is 76,800 pixels).
  const int chunks = plane >= 20000 ? std::min(internal::ResolveThreads(pb.num_threads), h) : 1;
  std::vector<double> acc(4 * static_cast<size_t>(chunks), 0.0);
  internal::ParallelFor(
      chunks, [&](int c) { k.energy(a, h * c / chunks, h * (c + 1) / chunks, &acc[4 * c]); });
  double t[4] = {0, 0, 0, 0};
  for (int c = 0; c < chunks; ++c) {
    for (int i = 0; i < 4; ++i) t[i] += acc[4 * c + i];
  }
  return (t[0] + t[1]) + (t[2] + t[3]);
}

}  // namespace rivage::flow
