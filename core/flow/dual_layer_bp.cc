#include "core/flow/dual_layer_bp.h"

#include <emmintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/flow/huge_page_allocator.h"
#include "core/flow/parallel.h"
#include "core/util/error.h"
#include "core/util/feedback.h"

namespace rivage {
namespace {

constexpr int kMaxLabels = 161;  // radius 80

// kN > 0: label count known at compile time (loops unrolled and vectorised);
// kN == 0: run-time count, for unusual radii.
template <int kN>
class DualLayerSolver {
 public:
  DualLayerSolver(const BpProblem& pb, BpWorkspace* ws)
      : pb_(pb),
        n_(kN > 0 ? kN : pb.num_labels()),
        w_(pb.width),
        h_(pb.height),
        p_(w_ * h_),
        ws_(ws != nullptr ? ws : &own_),
        msg_{{&ws_->buffers[0], &ws_->buffers[1], &ws_->buffers[2], &ws_->buffers[3]},
             {&ws_->buffers[4], &ws_->buffers[5], &ws_->buffers[6], &ws_->buffers[7]}},
        cross_{&ws_->buffers[8], &ws_->buffers[9]},
        base_(&ws_->buffers[10]) {
    threads_ = flow_internal::ResolveThreads(pb.num_threads);
    // Thread start-up costs more than a small image's sweep.
    if (static_cast<long>(p_) * n_ < 20000) threads_ = 1;
    const size_t size = static_cast<size_t>(p_) * n_;
    base_->resize(size);
    for (int layer = 0; layer < 2; ++layer) {
      for (auto* m : msg_[layer]) m->assign(size, 0.0f);
      cross_[layer]->assign(size, 0.0f);
      centre_[layer].assign(p_, 0);
      const int* c = layer == 0 ? pb.centre_u : pb.centre_v;
      if (c != nullptr) std::copy(c, c + p_, centre_[layer].begin());
    }
  }

  BpSolution Solve(const FeedbackStage* stage, double begin, double end) {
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
        SweepVertical(layer);
        UpdateCross(1 - layer);
      }
      Decode(lu.data(), lv.data());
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
  enum Dir { kFromLeft = 0, kFromRight = 1, kFromUp = 2, kFromDown = 3 };

  // Truncated-L1 distance transform of h, read at the receiver's labels: the receiver's label
  // l means displacement c_q + l, the sender's l' means c_p + l', so their distance is
  // |l' − (l − delta)| with delta = c_p − c_q. Outside the sender's window the transform
  // grows with slope α from its end, so a clamped read plus α·overshoot is exact.
  inline void Send(const float* h, int delta, float* out) const {
    const int n = n_;
    const float alpha = pb_.alpha;
    float g[kN > 0 ? kN : kMaxLabels];
    float mn = h[0];
    g[0] = h[0];
    for (int l = 1; l < n; ++l) {
      g[l] = std::min(h[l], g[l - 1] + alpha);
      mn = std::min(mn, h[l]);
    }
    for (int l = n - 2; l >= 0; --l) g[l] = std::min(g[l], g[l + 1] + alpha);
    const float cap = mn + pb_.truncation;
    if (delta == 0) {
      for (int l = 0; l < n; ++l) out[l] = std::min(g[l], cap) - mn;
      return;
    }
    for (int l = 0; l < n; ++l) {
      const int x = l - delta;
      const int xc = std::min(std::max(x, 0), n - 1);
      const float v = g[xc] + alpha * static_cast<float>(std::abs(x - xc));
      out[l] = std::min(v, cap) - mn;
    }
  }

  // Send() for four independent senders at once, one per SSE lane (four rows of a horizontal
  // sweep, four columns of a vertical one), with h = b + m: the distance transform's min
  // chains run once for the four. Each lane performs exactly Send()'s float operations, in
  // the same order, so the messages are bit-identical to the scalar path.
  inline void Send4(const float* const b[4], const float* const m[4], const int delta[4],
                    float* const out[4]) const {
    const int n = n_;
    const float alpha = pb_.alpha;
    const __m128 va = _mm_set1_ps(alpha);
    alignas(16) float g[kN > 0 ? kN : kMaxLabels][4];
    __m128 prev =
        _mm_setr_ps(b[0][0] + m[0][0], b[1][0] + m[1][0], b[2][0] + m[2][0], b[3][0] + m[3][0]);
    __m128 mn = prev;
    _mm_store_ps(g[0], prev);
    for (int l = 1; l < n; ++l) {
      const __m128 h =
          _mm_setr_ps(b[0][l] + m[0][l], b[1][l] + m[1][l], b[2][l] + m[2][l], b[3][l] + m[3][l]);
      mn = _mm_min_ps(mn, h);
      prev = _mm_min_ps(h, _mm_add_ps(prev, va));
      _mm_store_ps(g[l], prev);
    }
    for (int l = n - 2; l >= 0; --l) {
      prev = _mm_min_ps(_mm_load_ps(g[l]), _mm_add_ps(prev, va));
      _mm_store_ps(g[l], prev);
    }
    alignas(16) float mins[4], caps[4];
    _mm_store_ps(mins, mn);
    _mm_store_ps(caps, _mm_add_ps(mn, _mm_set1_ps(pb_.truncation)));
    for (int i = 0; i < 4; ++i) {
      float* o = out[i];
      const float lo = mins[i], cap = caps[i];
      const int d = delta[i];
      if (d == 0) {
        for (int l = 0; l < n; ++l) o[l] = std::min(g[l][i], cap) - lo;
        continue;
      }
      for (int l = 0; l < n; ++l) {
        const int x = l - d;
        const int xc = std::min(std::max(x, 0), n - 1);
        const float v = g[xc][i] + alpha * static_cast<float>(std::abs(x - xc));
        o[l] = std::min(v, cap) - lo;
      }
    }
  }

  // base = self (η |displacement|, computed on the fly) + cross + the two messages along the other
  // axis, which stay fixed while the sweeps along one axis run; each sweep then adds one message.
  inline void Base(int layer, int p, int da, int db, float* base) const {
    const size_t o = static_cast<size_t>(p) * n_;
    const int d0 = centre_[layer][p] - pb_.radius;
    const float eta = pb_.eta;
    const float* c = cross_[layer]->data() + o;
    const float* ma = msg_[layer][da]->data() + o;
    const float* mb = msg_[layer][db]->data() + o;
    for (int l = 0; l < n_; ++l) {
      base[l] = eta * static_cast<float>(std::abs(d0 + l)) + c[l] + ma[l] + mb[l];
    }
  }

  // Forward (send right) then backward (send left) along each row. Along a row every message
  // waits for the previous one (a latency-bound chain of mins), so kRows rows advance in
  // lockstep and the CPU overlaps their independent chains.
  void SweepHorizontal(int layer) {
    constexpr int kRows = 4;
    const int* c = centre_[layer].data();
    float* from_left = msg_[layer][kFromLeft]->data();
    float* from_right = msg_[layer][kFromRight]->data();
    const int n = n_;
    const int blocks = (h_ + kRows - 1) / kRows;
#pragma omp parallel num_threads(threads_) if (threads_ > 1)
    {
      std::vector<float> base(static_cast<size_t>(w_) * n * kRows);
      float hbuf[kN > 0 ? kN : kMaxLabels];
#pragma omp for schedule(static)
      for (int blk = 0; blk < blocks; ++blk) {
        const int y0 = blk * kRows, rows = std::min(kRows, h_ - y0);
        for (int r = 0; r < rows; ++r) {
          for (int x = 0; x < w_; ++x) {
            Base(layer, (y0 + r) * w_ + x, kFromUp, kFromDown,
                 base.data() + (static_cast<size_t>(r) * w_ + x) * n);
          }
        }
        const float* bs[kRows];
        const float* ms[kRows];
        float* os[kRows];
        int ds[kRows];
        for (int x = 0; x + 1 < w_; ++x) {
          if (rows == kRows) {
            for (int r = 0; r < kRows; ++r) {
              const int p = (y0 + r) * w_ + x;
              bs[r] = base.data() + (static_cast<size_t>(r) * w_ + x) * n;
              ms[r] = from_left + static_cast<size_t>(p) * n;
              ds[r] = c[p] - c[p + 1];
              os[r] = from_left + static_cast<size_t>(p + 1) * n;
            }
            Send4(bs, ms, ds, os);
            continue;
          }
          for (int r = 0; r < rows; ++r) {
            const int p = (y0 + r) * w_ + x;
            const float* b = base.data() + (static_cast<size_t>(r) * w_ + x) * n;
            const float* m = from_left + static_cast<size_t>(p) * n;
            for (int l = 0; l < n; ++l) hbuf[l] = b[l] + m[l];
            Send(hbuf, c[p] - c[p + 1], from_left + static_cast<size_t>(p + 1) * n);
          }
        }
        for (int x = w_ - 1; x > 0; --x) {
          if (rows == kRows) {
            for (int r = 0; r < kRows; ++r) {
              const int p = (y0 + r) * w_ + x;
              bs[r] = base.data() + (static_cast<size_t>(r) * w_ + x) * n;
              ms[r] = from_right + static_cast<size_t>(p) * n;
              ds[r] = c[p] - c[p - 1];
              os[r] = from_right + static_cast<size_t>(p - 1) * n;
            }
            Send4(bs, ms, ds, os);
            continue;
          }
          for (int r = 0; r < rows; ++r) {
            const int p = (y0 + r) * w_ + x;
            const float* b = base.data() + (static_cast<size_t>(r) * w_ + x) * n;
            const float* m = from_right + static_cast<size_t>(p) * n;
            for (int l = 0; l < n; ++l) hbuf[l] = b[l] + m[l];
            Send(hbuf, c[p] - c[p - 1], from_right + static_cast<size_t>(p - 1) * n);
          }
        }
      }
    }
  }

  // Down then up along each column, columns split among threads.
  void SweepVertical(int layer) {
    const int* c = centre_[layer].data();
    float* from_up = msg_[layer][kFromUp]->data();
    float* from_down = msg_[layer][kFromDown]->data();
    float* base = base_->data();
    const int n = n_;
    const int chunks = threads_;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
    for (int k = 0; k < chunks; ++k) {
      float hbuf[kN > 0 ? kN : kMaxLabels];
      const int x0 = w_ * k / chunks, x1 = w_ * (k + 1) / chunks;
      // Four neighbouring columns at a time (Send4), the rest one by one.
      const float* bs[4];
      const float* ms[4];
      float* os[4];
      int ds[4];
      for (int y = 0; y < h_; ++y) {
        for (int x = x0; x < x1; ++x) {
          const int p = y * w_ + x;
          Base(layer, p, kFromLeft, kFromRight, base + static_cast<size_t>(p) * n);
        }
        if (y + 1 == h_) continue;
        int x = x0;
        for (; x + 4 <= x1; x += 4) {
          for (int i = 0; i < 4; ++i) {
            const int p = y * w_ + x + i;
            bs[i] = base + static_cast<size_t>(p) * n;
            ms[i] = from_up + static_cast<size_t>(p) * n;
            ds[i] = c[p] - c[p + w_];
            os[i] = from_up + static_cast<size_t>(p + w_) * n;
          }
          Send4(bs, ms, ds, os);
        }
        for (; x < x1; ++x) {
          const int p = y * w_ + x;
          const float* b = base + static_cast<size_t>(p) * n;
          const float* m = from_up + static_cast<size_t>(p) * n;
          for (int l = 0; l < n; ++l) hbuf[l] = b[l] + m[l];
          Send(hbuf, c[p] - c[p + w_], from_up + static_cast<size_t>(p + w_) * n);
        }
      }
      for (int y = h_ - 1; y > 0; --y) {
        int x = x0;
        for (; x + 4 <= x1; x += 4) {
          for (int i = 0; i < 4; ++i) {
            const int p = y * w_ + x + i;
            bs[i] = base + static_cast<size_t>(p) * n;
            ms[i] = from_down + static_cast<size_t>(p) * n;
            ds[i] = c[p] - c[p - w_];
            os[i] = from_down + static_cast<size_t>(p - w_) * n;
          }
          Send4(bs, ms, ds, os);
        }
        for (; x < x1; ++x) {
          const int p = y * w_ + x;
          const float* b = base + static_cast<size_t>(p) * n;
          const float* m = from_down + static_cast<size_t>(p) * n;
          for (int l = 0; l < n; ++l) hbuf[l] = b[l] + m[l];
          Send(hbuf, c[p] - c[p - w_], from_down + static_cast<size_t>(p - w_) * n);
        }
      }
    }
  }

  // self + all four spatial messages: a layer's belief without the cross message.
  inline void Spatial(int layer, int p, float* h) const {
    const size_t o = static_cast<size_t>(p) * n_;
    const int d0 = centre_[layer][p] - pb_.radius;
    const float eta = pb_.eta;
    const float* m0 = msg_[layer][0]->data() + o;
    const float* m1 = msg_[layer][1]->data() + o;
    const float* m2 = msg_[layer][2]->data() + o;
    const float* m3 = msg_[layer][3]->data() + o;
    for (int l = 0; l < n_; ++l) {
      h[l] = eta * static_cast<float>(std::abs(d0 + l)) + m0[l] + m1[l] + m2[l] + m3[l];
    }
  }

  // Message from the other layer into `to_layer` through the data term: n² mins per pixel.
  void UpdateCross(int to_layer) {
    const int from = 1 - to_layer;
    const int n = n_;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
    for (int p = 0; p < p_; ++p) {
      float hf[kN > 0 ? kN : kMaxLabels];
      const size_t o = static_cast<size_t>(p) * n;
      // The sender's belief without what the receiver told it.
      Spatial(from, p, hf);
      const float* d = pb_.data_cost + o * n;
      float* out = cross_[to_layer]->data() + o;
      if (to_layer == 1) {  // out[lv] = min_lu D[lv][lu] + hu[lu]
        for (int lv = 0; lv < n; ++lv) {
          const float* row = d + static_cast<size_t>(lv) * n;
          float m = row[0] + hf[0];
          for (int lu = 1; lu < n; ++lu) m = std::min(m, row[lu] + hf[lu]);
          out[lv] = m;
        }
      } else {  // out[lu] = min_lv D[lv][lu] + hv[lv]
        for (int lu = 0; lu < n; ++lu) out[lu] = d[lu] + hf[0];
        for (int lv = 1; lv < n; ++lv) {
          const float* row = d + static_cast<size_t>(lv) * n;
          const float add = hf[lv];
          for (int lu = 0; lu < n; ++lu) out[lu] = std::min(out[lu], row[lu] + add);
        }
      }
      float mn = out[0];
      for (int l = 1; l < n; ++l) mn = std::min(mn, out[l]);
      for (int l = 0; l < n; ++l) out[l] -= mn;
    }
  }

  // Joint decision per pixel: argmin over (l_u, l_v) of D + both layers' spatial beliefs.
  void Decode(int* lu, int* lv) const {
    const int n = n_;
#pragma omp parallel for schedule(static) num_threads(threads_) if (threads_ > 1)
    for (int p = 0; p < p_; ++p) {
      float hu[kN > 0 ? kN : kMaxLabels], hv[kN > 0 ? kN : kMaxLabels];
      Spatial(0, p, hu);
      Spatial(1, p, hv);
      const float* d = pb_.data_cost + static_cast<size_t>(p) * n * n;
      float best = std::numeric_limits<float>::infinity();
      int bu = 0, bv = 0;
      for (int b = 0; b < n; ++b) {
        const float* row = d + static_cast<size_t>(b) * n;
        for (int a = 0; a < n; ++a) {
          const float e = row[a] + hu[a] + hv[b];
          if (e < best) {
            best = e;
            bu = a;
            bv = b;
          }
        }
      }
      lu[p] = bu;
      lv[p] = bv;
    }
  }

  const BpProblem& pb_;
  const int n_;
  const int w_, h_, p_;
  int threads_ = 1;
  using Buffer = std::vector<float, HugePageAllocator<float>>;
  BpWorkspace own_;  // used when the caller gives no workspace
  BpWorkspace* ws_;
  Buffer* msg_[2][4];  // [layer][direction the message came from]
  Buffer* cross_[2];   // message received by a layer from the other one
  Buffer* base_;       // scratch of SweepVertical
  std::vector<int> centre_[2];
};

template <int kN>
BpSolution Run(const BpProblem& pb, const FeedbackStage* stage, double begin, double end,
               BpWorkspace* ws) {
  DualLayerSolver<kN> solver(pb, ws);
  return solver.Solve(stage, begin, end);
}

}  // namespace

BpSolution SolveDualLayerBp(const BpProblem& pb, const FeedbackStage* stage, double begin,
                            double end, BpWorkspace* ws) {
  RIVAGE_CHECK(pb.width > 0 && pb.height > 0, "dual-layer BP: empty problem");
  RIVAGE_CHECK(pb.radius >= 0 && pb.num_labels() <= kMaxLabels,
               "dual-layer BP: search radius must be in [0, 80]");
  RIVAGE_CHECK(pb.data_cost != nullptr, "dual-layer BP: no data cost");
  RIVAGE_CHECK(pb.alpha >= 0 && pb.truncation >= 0 && pb.eta >= 0,
               "dual-layer BP: alpha, d and eta must be >= 0");
  switch (pb.num_labels()) {
    case 3:
      return Run<3>(pb, stage, begin, end, ws);
    case 5:
      return Run<5>(pb, stage, begin, end, ws);
    case 7:
      return Run<7>(pb, stage, begin, end, ws);
    case 9:
      return Run<9>(pb, stage, begin, end, ws);
    case 11:
      return Run<11>(pb, stage, begin, end, ws);
    case 13:
      return Run<13>(pb, stage, begin, end, ws);
    case 21:
      return Run<21>(pb, stage, begin, end, ws);
    default:
      return Run<0>(pb, stage, begin, end, ws);
  }
}

double DualLayerEnergy(const BpProblem& pb, const int* lu, const int* lv) {
  const int w = pb.width, h = pb.height, n = pb.num_labels(), r = pb.radius;
  auto cu = [&](int p) { return (pb.centre_u ? pb.centre_u[p] : 0) + lu[p] - r; };
  auto cv = [&](int p) { return (pb.centre_v ? pb.centre_v[p] : 0) + lv[p] - r; };
  auto smooth = [&](int a, int b) {
    return std::min(pb.alpha * static_cast<float>(std::abs(a - b)), pb.truncation);
  };
  double total = 0.0;
  for (int y = 0; y < h; ++y) {
    double row_sum = 0.0;
    for (int x = 0; x < w; ++x) {
      const int p = y * w + x;
      const int u = cu(p), v = cv(p);
      row_sum += pb.data_cost[(static_cast<size_t>(p) * n + lv[p]) * n + lu[p]];
      row_sum += pb.eta * static_cast<float>(std::abs(u) + std::abs(v));
      if (x + 1 < w) row_sum += smooth(u, cu(p + 1)) + smooth(v, cv(p + 1));
      if (y + 1 < h) row_sum += smooth(u, cu(p + w)) + smooth(v, cv(p + w));
    }
    total += row_sum;
  }
  return total;
}

}  // namespace rivage
