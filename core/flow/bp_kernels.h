#pragma once

#include <cstddef>
#include <vector>

// The inner loops of the dual-layer BP solver (dual_layer_bp.cc), on label planes: every
// buffer holds n planes of `plane` floats, label l of pixel p at [l * plane + p], so SIMD
// lanes run over neighbouring pixels. Each kernel is compiled portably (generic vectors, any
// processor) and on x86-64 for SSE2, AVX2 and AVX-512 (chosen at run time); all perform the same
// float operations in the same order per pixel, so they give bit-identical messages and labels.
namespace rivage::flow::bp_kernels {

// The data term D (n·n planes, D(l_u, l_v) at plane l_v·n + l_u): weight_p · min(cost, cap).
struct DataTerm {
  const unsigned short* cost = nullptr;
  size_t plane = 0;               // values from one label pair's plane to the next
  const float* weight = nullptr;  // null: 1
  float cap = 0;                  // +inf: none
};

// Messages along one axis of a domain `width` × `height` (row-major, rows `width` apart):
// lanes run along a row, the chain of messages runs down the columns. The horizontal sweep of
// the image is this sweep on the transposed image. A layer keeps only the sum of its two
// messages along an axis (what every belief reads): the forward pass stores the messages
// from above in `sum`, the backward pass adds those from below, which it carries row to row
// in `chain`.
struct CrossArgs;

struct SweepArgs {
  int n = 0;  // labels
  float alpha = 0, truncation = 0;
  int width = 0, height = 0;
  size_t plane = 0;
  // n planes: the node's belief without the chain's messages. When null, it is computed on
  // the fly as η|centre − radius + l| + parts[0] + parts[1] (BeliefArgs' order).
  const float* base = nullptr;
  const float* parts[2] = {nullptr, nullptr};
  float eta = 0;
  int radius = 0;
  const int* centre = nullptr;  // window centre of pixel (x, y) at centre[y * centre_stride + x]
  size_t centre_stride = 0;
  // n planes: out, message from the row above + message from the row below.
  float* sum = nullptr;
  // n planes of `width` values chain_plane apart: scratch, one row of messages from below.
  float* chain = nullptr;
  size_t chain_plane = 0;
  // Optional (domain = the image): the cross message the swept layer sends next, computed
  // row by row as the backward pass finishes each row, into the buffer `parts` read.
  const CrossArgs* cross = nullptr;
};

// What every per-pixel kernel needs: the label count, the plane size, and the η term
// η|centre − radius + l| of each label.
struct NodeTerms {
  int n = 0;
  size_t plane = 0;
  float eta = 0;
  int radius = 0;
};

// A layer's node belief from its own term and messages, per pixel:
// out = η|centre − radius + l| + in[0] + in[1] + ... (summed in this order).
struct BeliefArgs : NodeTerms {
  const int* centre = nullptr;
  const float* in[4] = {nullptr, nullptr, nullptr, nullptr};
  int num_in = 0;
  // Pixel p's label l goes to out[l * out_plane + p − out_origin].
  float* out = nullptr;
  size_t out_plane = 0, out_origin = 0;
};

// The u↔v message through the data term D: the sender's belief (η term + its horizontal then
// its vertical summed messages, SweepArgs::sum), minimised over its labels.
struct CrossArgs : NodeTerms {
  DataTerm data;
  const int* centre = nullptr;   // the sender's centres
  const float* spatial[2] = {};  // the sender's summed messages: horizontal, vertical
  bool to_v = false;             // true: u sends to v
  float* out = nullptr;          // n planes, normalised to a minimum of 0
  // v → u only: when label_u is set, also decodes the joint labels, the argmin over
  // (l_u, l_v) of D + both layers' spatial beliefs (the pass reads D once for both), from u's
  // own centres and messages.
  const int* u_centre = nullptr;
  const float* u_spatial[2] = {};
  int* label_u = nullptr;
  int* label_v = nullptr;
};

// L1 distances of one descriptor (128 bytes at `a`) to `count` descriptors 128 bytes apart
// from `b`, at out[k * out_stride]: a row of the SIFT Flow data term.
struct DistanceArgs {
  const unsigned char* a = nullptr;
  const unsigned char* b = nullptr;
  int count = 0;
  unsigned short* out = nullptr;
  size_t out_stride = 0;
};

// One row of dense SIFT descriptors from the pooled orientation planes (dense_sift.cc):
// element k = (j·4 + i)·8 + b of pixel x is rows[j][b][clamp(x + offset[i])], then Lowe's
// normalisation with a contrast floor, into bytes (128 per pixel at out).
struct DescribeArgs {
  const float* rows[4][8] = {};
  int offset[4] = {};
  int width = 0;
  float norm_floor = 0;
  unsigned char* out = nullptr;
};

// The terms of DualLayerEnergy (dual_layer_bp.h) for labels label_u / label_v on rows
// [y0, y1) of a width × height level, each computed as that definition does in float and added
// to acc (data, η, horizontal and vertical smoothness) in double, where every partial sum is
// exact: the lanes may add them in any order.
struct EnergyArgs {
  int width = 0, height = 0, n = 0, radius = 0;
  DataTerm data;                  // plane = width · height
  const int* centre_u = nullptr;  // null: 0
  const int* centre_v = nullptr;
  const int* label_u = nullptr;
  const int* label_v = nullptr;
  float eta = 0, alpha = 0, truncation = 0;
};

// One row of the 2×2-grouped data term (dual_layer_bp.cc, GroupProblem) for one label pair:
// for x in [0, width), with q = 2x on the fine rows `row0` and `row1` (null: the fine image
// has no second row here) and fine_width values each,
//   sum = D(q) + D(q + 1) + D(q of row1) + D(q + 1 of row1)   (the terms inside the image,
//         added in this order, each D = weight · min(cost, cap) as DataTerm),
//   out[x] = min(65535, ⌊sum / group_weight[x] + 0.5⌋).
struct GroupArgs {
  const unsigned short* row0 = nullptr;
  const unsigned short* row1 = nullptr;
  const float* weight0 = nullptr;  // the fine weights of those rows; null: 1
  const float* weight1 = nullptr;
  float cap = 0;  // +inf: none
  int fine_width = 0;
  int width = 0;
  const float* group_weight = nullptr;
  unsigned short* out = nullptr;
};

struct Kernels {
  const char* name;
  int lanes;
  // Columns [x0, x1) of the domain; x0 a multiple of `lanes` keeps the loads whole.
  void (*sweep)(const SweepArgs&, int x0, int x1);
  // Pixels [p0, p1).
  void (*belief)(const BeliefArgs&, size_t p0, size_t p1);
  void (*cross)(const CrossArgs&, size_t p0, size_t p1);
  void (*distances)(const DistanceArgs&);
  // dst[x * dst_stride + y] = src[y * src_stride + x] for a w × h block (lanes × lanes tiles).
  void (*transpose)(const float* src, int w, int h, size_t src_stride, float* dst,
                    size_t dst_stride);
  void (*describe_row)(const DescribeArgs&);
  void (*energy)(const EnergyArgs&, int y0, int y1, double acc[4]);
  void (*group_row)(const GroupArgs&);
  // out[x] = in[x / 2] for x in [0, width), in place too: out may start at or after in (the
  // multigrid start spreads each group's message to its pixels within one buffer).
  void (*spread_row)(const float* in, float* out, int width);
};

// Generic vectors only: every processor (bp_kernels_portable.cc).
const Kernels& PortableKernels();
// x86-64 only (CMake compiles them there alone): call them through RunnableKernels().
const Kernels& Sse2Kernels();
const Kernels& Avx2Kernels();
const Kernels& Avx512Kernels();
// Whether this build and CPU can run Avx2Kernels() / Avx512Kernels() (false off x86-64).
bool HasAvx2();
bool HasAvx512();
// Every build this processor runs, portable first (then SSE2, AVX2, AVX-512 on x86-64).
std::vector<const Kernels*> RunnableKernels();
// The widest the CPU runs (AVX-512, AVX2, SSE2, else portable);
// RIVAGE_FLOW_KERNELS=portable|sse2|avx2 caps it (to compare or time them).
const Kernels& BestKernels();

}  // namespace rivage::flow::bp_kernels
