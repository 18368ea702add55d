#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/flow/huge_page_allocator.h"

namespace rivage {
class Feedback;
}  // namespace rivage

namespace rivage::flow {

namespace bp_kernels {
struct Kernels;
}

// One level of the SIFT Flow energy, ready for the dual-layer loopy belief propagation of
// Liu et al. (TPAMI 2011, §3.2). Each pixel p has a horizontal node u and a vertical node v,
// each with `num_labels` = 2r+1 integer labels; label l stands for the displacement
// centre(p) + l - r, so windows follow a per-pixel centre (the upsampled coarser flow).
//   E = Σ_p D_p(l_u, l_v) + η Σ_p (|u_p| + |v_p|)
//     + Σ_{p~q} min(α|u_p − u_q|, d) + min(α|v_p − v_q|, d)      (4-neighbours)
struct BpProblem {
  int width = 0;
  int height = 0;
  int radius = 0;  // num_labels = 2 * radius + 1 per layer
  // D_p(l_u, l_v) = weight_p · min(c, cap) with the integer cost c (a SIFT L1 distance: at
  // most 128·255) at data_cost[(l_v * n + l_u) * width * height + p], n = num_labels: one
  // plane of pixels per label pair, so that SIMD lanes run over neighbouring pixels, in 16
  // bits to halve the memory the solver streams through.
  const uint16_t* data_cost = nullptr;
  const float* data_weight = nullptr;  // per pixel; null means 1 everywhere
  float data_cap = 0.0f;               // 0 means none
  // D_p(l_u, l_v) for label pair k = l_v * n + l_u, exactly as the solver computes it.
  float DataCost(size_t p, int k) const;
  // Per-pixel window centres (displacements); null means all zero.
  const int* centre_u = nullptr;
  const int* centre_v = nullptr;
  float alpha = 2.0f * 255.0f;        // smoothness slope
  float truncation = 40.0f * 255.0f;  // smoothness cap d
  float eta = 0.005f * 255.0f;        // small-displacement weight
  int iterations = 30;
  // Early stop: after `patience` iterations without lowering the best energy by more than
  // tolerance * |best|. patience <= 0 runs every iteration (the original's behaviour).
  double tolerance = 0.0;
  int patience = 0;
  // Multigrid start (the release's "hierarchy", Liu et al. §3.2): when grids > 0, the same
  // problem on 2×2-grouped pixels is solved first, for grid_iterations (itself started the same
  // way from grids − 1 coarser grids), and its last messages, copied to the four pixels of each
  // group, start this one. Without it BP settles near its zero start on large displacements.
  // The grouped problem: D = the group's summed D (stored as its total data weight × the mean
  // rounded to 16 bits), centre = the children's mean centre (truncated toward zero, as
  // the release's integer division), η / 2, the same α and d.
  int grids = 0;
  int grid_iterations = 2;
  int num_threads = 0;  // 0 = all cores
  // Inner loops (bp_kernels.h): null picks AVX2 where the CPU has it, else SSE2. Both give
  // the same bits; tests set it to compare them.
  const bp_kernels::Kernels* kernels = nullptr;

  int num_labels() const { return 2 * radius + 1; }
};

struct BpSolution {
  // Chosen labels (0 .. num_labels-1) per pixel; displacement = centre + label - radius.
  std::vector<int> label_u;
  std::vector<int> label_v;
  double energy = 0.0;
  int iterations_run = 0;
  std::vector<double> energy_per_iteration;
};

// Values from one label plane of a message buffer to the next, for planes of `pixels` values:
// a multiple of 4 kB plus one cache line. Planes a multiple of 4 kB apart all fall in the same
// set of the L1 cache, and the sweeps stream 20 to 70 planes at once (for the sizes images
// come in, w·h·4 bytes is such a multiple): the extra line gives each plane of a pixel a set
// of its own.
size_t BpPlaneStride(size_t pixels);

// Scratch memory of the solver, reusable across calls (e.g. the levels of one pyramid):
// fresh pages are expensive to fault in, so the buffers are kept and grown with the levels.
struct BpWorkspace {
  // Per layer the sum of its horizontal messages and that of its vertical ones (all that the
  // beliefs read), and the cross message.
  static constexpr int kBuffers = 5;
  // What each buffer holds for a problem of `pixels` × `num_labels`: its planes
  // (BpPlaneStride apart), after an offset that differs from buffer to buffer (their starts
  // are 4 kB-aligned, so their planes too would share sets).
  static size_t BufferValues(size_t pixels, int num_labels);
  // Per-thread band of the horizontal sweep: three such arrays of num_labels planes and a
  // chain of num_labels × 32.
  static size_t BandValues(int width, int num_labels);
  std::vector<float, HugePageAllocator<float>> buffers[kBuffers];
  // Per thread: a band of rows of the horizontal sweep, transposed (a few MB).
  std::vector<std::vector<float, HugePageAllocator<float>>> bands;
  // The vertical sweep's chain: one row of messages per label (a few kB).
  std::vector<float> chain;
  std::vector<uint16_t, HugePageAllocator<uint16_t>> data_cost;  // the caller's costs
  // Room for problems of up to `values` (BufferValues) per buffer, where what the buffers hold
  // is done with: a buffer too small is freed before the larger one is made, so that the two
  // never coexist.
  void Grow(size_t values) {
    for (auto& b : buffers) {
      if (b.capacity() >= values) continue;
      std::vector<float, HugePageAllocator<float>>().swap(b);
      b.reserve(values);
    }
  }
};

// Min-sum BP with forward/backward sweeps per layer (the O(n) truncated-L1 distance transform
// for spatial messages, an n² min for the u↔v message). A layer keeps only the sum of its two
// horizontal messages and that of its two vertical ones (a sweep never reads the messages it
// replaces); a belief adds, in this order, the η term, the cross message where it counts, the
// horizontal sum and the vertical one, then the message the sweep carries. Unlike the original
// release, returns the lowest-energy labelling seen over the iterations, not the last one.
// Throws rivage::Cancelled through `stage` when cancelled; reports iterations as progress from
// progress_begin to progress_end of the stage.
BpSolution SolveDualLayerBp(const BpProblem& problem, Feedback* stage = nullptr,
                            double progress_begin = 0.0, double progress_end = 1.0,
                            BpWorkspace* workspace = nullptr);

// The energy above for given labels (the exact objective the solver minimises).
double DualLayerEnergy(const BpProblem& problem, const int* label_u, const int* label_v);

}  // namespace rivage::flow
