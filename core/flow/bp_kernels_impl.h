// The BP kernels of bp_kernels.h, written once on GCC vector types and compiled per
// instruction set: included by bp_kernels_<isa>.cc inside its own namespace, with
// RIVAGE_BP_LANES (4, 8 or 16) defined, and RIVAGE_BP_PORTABLE where no x86 intrinsic may be
// used (the portable build: GCC's generic vectors only, for any processor). No inline function or
// template of the standard library is used here: the linker keeps one copy of each such function
// for the whole program, and the AVX2 copy must never run on a CPU without AVX2.
//
// Every lane performs the float operations of the scalar definitions (dual_layer_bp.h) in
// the same order, so both builds give the same bits.

namespace {

constexpr int kL = RIVAGE_BP_LANES;
constexpr int kMaxN = 161;  // radius 80, as dual_layer_bp.cc checks
typedef float V __attribute__((vector_size(kL * sizeof(float))));
typedef int VI __attribute__((vector_size(kL * sizeof(int))));

// Whole loads and stores (unaligned) when kFull, else `count` < kL values at the end of a row.
template <bool kFull>
inline V Load(const float* p, int count) {
  V v = {};
  __builtin_memcpy(&v, p, kFull ? sizeof(V) : count * sizeof(float));
  return v;
}
template <bool kFull>
inline VI LoadI(const int* p, int count) {
  VI v = {};
  __builtin_memcpy(&v, p, kFull ? sizeof(VI) : count * sizeof(int));
  return v;
}
template <bool kFull>
inline void Store(float* p, V v, int count) {
  __builtin_memcpy(p, &v, kFull ? sizeof(V) : count * sizeof(float));
}
template <bool kFull>
inline void StoreI(int* p, VI v, int count) {
  __builtin_memcpy(p, &v, kFull ? sizeof(VI) : count * sizeof(int));
}
// D for kL pixels from the 16-bit costs: weight · min(cost, cap), as BpProblem::DataCost.
typedef unsigned short VU16 __attribute__((vector_size(kL * sizeof(unsigned short))));
struct DataLoader {
  const unsigned short* cost;
  V weight;
  V cap;
};
// Weight 1 and no cap: D = cost (kPlain).
inline bool IsPlain(const bp_kernels::DataTerm& d) {
  return d.weight == nullptr && !(d.cap < __builtin_inff());
}
template <bool kFull>
inline DataLoader MakeLoader(const bp_kernels::DataTerm& d, size_t p, int count);
template <bool kFull, bool kPlain>
inline V LoadD(const DataLoader& l, size_t offset, int count) {
  VU16 c = {};
  __builtin_memcpy(&c, l.cost + offset, kFull ? sizeof(VU16) : count * sizeof(unsigned short));
  const V f = __builtin_convertvector(c, V);
  if (kPlain) return f;
  return l.weight * (l.cap < f ? l.cap : f);
}

inline V Splat(float x) { return V{} + x; }
inline VI SplatI(int x) { return VI{} + x; }
template <bool kFull>
inline DataLoader MakeLoader(const bp_kernels::DataTerm& d, size_t p, int count) {
  DataLoader l;
  l.cost = d.cost + p;
  l.cap = Splat(d.cap);
  l.weight = d.weight != nullptr ? Load<kFull>(d.weight + p, count) : Splat(1.0f);
  return l;
}

// The same value as std::min for the numbers BP meets (no NaN, no negative zero).
inline V Min(V a, V b) { return a < b ? a : b; }
inline VI AbsI(VI x) { return x < 0 ? -x : x; }
inline V ToFloat(VI x) { return __builtin_convertvector(x, V); }
inline int MinInt(int a, int b) { return a < b ? a : b; }
inline int MaxInt(int a, int b) { return a > b ? a : b; }

// η|centre − radius + l| for label l, per lane.
inline V SelfTerm(VI d0, int l, V eta) { return eta * ToFloat(AbsI(d0 + l)); }

// The truncated-L1 distance transform of h, read at the receiver's labels (Send() of the
// scalar solver): out[l] = min(g[clamp(l − δ)] + α·overshoot, min h + d) − min h, with
// δ = c_sender − c_receiver per lane.
template <int kN>
inline void Send(int n, const V* h, VI delta, int count, V alpha, V truncation, V* out) {
  V g[kN > 0 ? kN : kMaxN];
  V mn = h[0];
  g[0] = h[0];
  for (int l = 1; l < n; ++l) {
    g[l] = Min(h[l], g[l - 1] + alpha);
    mn = Min(mn, h[l]);
  }
  for (int l = n - 2; l >= 0; --l) g[l] = Min(g[l], g[l + 1] + alpha);
  const V cap = mn + truncation;
  // Most neighbours share their window centre: test all lanes at once (unused lanes are 0).
  unsigned long long bits[sizeof(VI) / 8];
  __builtin_memcpy(bits, &delta, sizeof(VI));
  unsigned long long any = 0;
  for (unsigned long long b : bits) any |= b;
  if (any == 0) {
    for (int l = 0; l < n; ++l) out[l] = Min(g[l], cap) - mn;
    return;
  }
  int dmin = 0, dmax = 0;
  for (int i = 0; i < count; ++i) {
    dmin = MinInt(dmin, delta[i]);
    dmax = MaxInt(dmax, delta[i]);
  }
  for (int l = 0; l < n; ++l) {
    const VI x = l - delta;
    const VI xc = x < 0 ? SplatI(0) : (x > n - 1 ? SplatI(n - 1) : x);
    // The lanes read g at labels between these two.
    const int k0 = MaxInt(0, MinInt(n - 1, l - dmax)), k1 = MaxInt(0, MinInt(n - 1, l - dmin));
    V v = g[k0];
    for (int k = k0 + 1; k <= k1; ++k) v = xc == k ? g[k] : v;
    v = v + alpha * ToFloat(AbsI(x - xc));
    out[l] = Min(v, cap) - mn;
  }
}

// Calls f(Whole<true or false>(), begin, count) over [p0, p1) in groups of kL lanes: whole
// groups, then the rest, so the whole loads are fixed-size copies the compiler turns into
// single vector moves.
template <bool kWhole>
struct Whole {
  static constexpr bool value = kWhole;
};
// A ragged end is done as a whole group that ends at p1, overlapping the previous one: every
// caller computes its outputs from inputs that the overlapped lanes did not change, so those
// lanes get the same values again; only a range shorter than a group takes partial loads.
template <typename F>
inline void ForGroups(size_t p0, size_t p1, F&& f) {
  size_t p = p0;
  for (; p + kL <= p1; p += kL) f(Whole<true>(), p, kL);
  if (p == p1) return;
  if (p1 - p0 >= static_cast<size_t>(kL)) {
    f(Whole<true>(), p1 - kL, kL);
  } else {
    f(Whole<false>(), p, static_cast<int>(p1 - p));
  }
}

template <int kN>
void BeliefT(const bp_kernels::BeliefArgs& a, size_t p0, size_t p1) {
  const int n = kN > 0 ? kN : a.n;
  const V eta = Splat(a.eta);
  ForGroups(p0, p1, [&](auto whole, size_t p, int count) {
    constexpr bool kFull = decltype(whole)::value;
    const VI d0 = LoadI<kFull>(a.centre + p, count) - a.radius;
    for (int l = 0; l < n; ++l) {
      const size_t o = l * a.plane + p;
      V v = SelfTerm(d0, l, eta);
      for (int k = 0; k < a.num_in; ++k) v = v + Load<kFull>(a.in[k] + o, count);
      Store<kFull>(a.out + l * a.out_plane + p - a.out_origin, v, count);
    }
  });
}

// η term + a layer's summed spatial messages: its horizontal (from the left + from the right)
// then its vertical (from above + from below) ones.
template <int kN, bool kFull>
inline void SpatialBelief(int n, size_t plane, size_t p, int count, VI d0, V eta,
                          const float* const m[2], V* out) {
  for (int l = 0; l < n; ++l) {
    const size_t o = l * plane + p;
    out[l] = SelfTerm(d0, l, eta) + Load<kFull>(m[0] + o, count) + Load<kFull>(m[1] + o, count);
  }
}

// One group of kL pixels of CrossT.
template <int kN, bool kPlain, bool kFull>
inline void CrossGroup(const bp_kernels::CrossArgs& a, size_t p, int count) {
  const int n = kN > 0 ? kN : a.n;
  const size_t plane = a.plane;
  const V eta = Splat(a.eta);
  V hf[kN > 0 ? kN : kMaxN], hu[kN > 0 ? kN : kMaxN], out[kN > 0 ? kN : kMaxN];
  const DataLoader data = MakeLoader<kFull>(a.data, p, count);
  const VI d0 = LoadI<kFull>(a.centre + p, count) - a.radius;
  SpatialBelief<kN, kFull>(n, plane, p, count, d0, eta, a.spatial, hf);
  const size_t dp = a.data.plane;
  if (a.to_v) {  // out[lv] = min_lu D(lu, lv) + hu[lu]
    for (int lv = 0; lv < n; ++lv) {
      const size_t row = static_cast<size_t>(lv) * n * dp;
      V m = LoadD<kFull, kPlain>(data, row, count) + hf[0];
      for (int lu = 1; lu < n; ++lu) {
        m = Min(m, LoadD<kFull, kPlain>(data, row + lu * dp, count) + hf[lu]);
      }
      out[lv] = m;
    }
  } else if (a.label_u == nullptr) {  // out[lu] = min_lv D(lu, lv) + hv[lv]
    for (int lu = 0; lu < n; ++lu) out[lu] = LoadD<kFull, kPlain>(data, lu * dp, count) + hf[0];
    for (int lv = 1; lv < n; ++lv) {
      const size_t row = static_cast<size_t>(lv) * n * dp;
      for (int lu = 0; lu < n; ++lu) {
        out[lu] = Min(out[lu], LoadD<kFull, kPlain>(data, row + lu * dp, count) + hf[lv]);
      }
    }
  } else {  // the same, and the joint argmin of D + hu + hv (hv = hf) on the same loads
    SpatialBelief<kN, kFull>(n, plane, p, count, LoadI<kFull>(a.u_centre + p, count) - a.radius,
                             eta, a.u_spatial, hu);
    V best = Splat(__builtin_inff());
    VI bu = SplatI(0), bv = SplatI(0);
    for (int lv = 0; lv < n; ++lv) {
      const size_t row = static_cast<size_t>(lv) * n * dp;
      for (int lu = 0; lu < n; ++lu) {
        const V d = LoadD<kFull, kPlain>(data, row + lu * dp, count);
        out[lu] = lv == 0 ? d + hf[0] : Min(out[lu], d + hf[lv]);
        const V e = d + hu[lu] + hf[lv];
        const VI better = e < best;
        best = better ? e : best;
        bu = better ? SplatI(lu) : bu;
        bv = better ? SplatI(lv) : bv;
      }
    }
    StoreI<kFull>(a.label_u + p, bu, count);
    StoreI<kFull>(a.label_v + p, bv, count);
  }
  V mn = out[0];
  for (int l = 1; l < n; ++l) mn = Min(mn, out[l]);
  for (int l = 0; l < n; ++l) Store<kFull>(a.out + l * plane + p, out[l] - mn, count);
}

template <int kN, bool kPlain>
void CrossT(const bp_kernels::CrossArgs& a, size_t p0, size_t p1) {
  ForGroups(p0, p1, [&](auto whole, size_t p, int count) {
    CrossGroup<kN, kPlain, decltype(whole)::value>(a, p, count);
  });
}

// Exact groups of kL lanes over [p0, p1): whole ones, then a partial one. The backward pass
// updates its sums and its chain in place, so no lane may be done twice (ForGroups' overlap).
template <typename F>
inline void ForExactGroups(size_t p0, size_t p1, F&& f) {
  size_t p = p0;
  for (; p + kL <= p1; p += kL) f(Whole<true>(), p, kL);
  if (p < p1) f(Whole<false>(), p, static_cast<int>(p1 - p));
}

template <int kN, bool kPlain>
void SweepT(const bp_kernels::SweepArgs& a, int x0, int x1) {
  const int n = kN > 0 ? kN : a.n;
  const int w = a.width, h = a.height;
  const size_t plane = a.plane, cp = a.chain_plane;
  const V alpha = Splat(a.alpha), truncation = Splat(a.truncation), eta = Splat(a.eta);
  V hv[kN > 0 ? kN : kMaxN], out[kN > 0 ? kN : kMaxN];
  float* const sum = a.sum;
  float* const chain = a.chain;
  // The node's belief without the chain's messages, plus the message m (kL lanes at p).
  const auto belief = [&](auto whole, const int* centre, size_t p, int count, const float* m,
                          size_t m_plane) {
    constexpr bool kFull = decltype(whole)::value;
    if (a.base != nullptr) {
      for (int l = 0; l < n; ++l) {
        hv[l] = Load<kFull>(a.base + l * plane + p, count) + Load<kFull>(m + l * m_plane, count);
      }
    } else {
      const VI d0 = LoadI<kFull>(centre + p, count) - a.radius;
      for (int l = 0; l < n; ++l) {
        const size_t o = l * plane + p;
        const V base = SelfTerm(d0, l, eta) + Load<kFull>(a.parts[0] + o, count) +
                       Load<kFull>(a.parts[1] + o, count);
        hv[l] = base + Load<kFull>(m + l * m_plane, count);
      }
    }
  };
  // Forward: nothing comes from above row 0; sum[y + 1] = the message row y sends down.
  for (int l = 0; l < n; ++l) {
    for (int x = x0; x < x1; ++x) sum[l * plane + x] = 0.0f;
  }
  for (int y = 0; y + 1 < h; ++y) {
    const size_t row = static_cast<size_t>(y) * w;
    const int* centre = a.centre + static_cast<size_t>(y) * a.centre_stride - row;
    const long centre_step = static_cast<long>(a.centre_stride);
    ForGroups(row + x0, row + x1, [&](auto whole, size_t p, int count) {
      constexpr bool kFull = decltype(whole)::value;
      belief(whole, centre, p, count, sum + p, plane);
      const VI c = LoadI<kFull>(centre + p, count);
      const VI delta = c - LoadI<kFull>(centre + p + centre_step, count);
      Send<kN>(n, hv, delta, count, alpha, truncation, out);
      for (int l = 0; l < n; ++l) Store<kFull>(sum + l * plane + p + w, out[l], count);
    });
  }
  // Backward: the chain holds the message row y receives from below (nothing below the last
  // row); sum[y] += it once row y has sent its own up.
  for (int l = 0; l < n; ++l) {
    for (int x = x0; x < x1; ++x) chain[l * cp + x] = 0.0f;
  }
  for (int y = h - 1; y >= 0; --y) {
    const size_t row = static_cast<size_t>(y) * w;
    const int* centre = a.centre + static_cast<size_t>(y) * a.centre_stride - row;
    const long centre_step = -static_cast<long>(a.centre_stride);
    ForExactGroups(row + x0, row + x1, [&](auto whole, size_t p, int count) {
      constexpr bool kFull = decltype(whole)::value;
      float* const from_below = chain + (p - row);
      if (y > 0) {
        belief(whole, centre, p, count, from_below, cp);
        const VI c = LoadI<kFull>(centre + p, count);
        const VI delta = c - LoadI<kFull>(centre + p + centre_step, count);
        Send<kN>(n, hv, delta, count, alpha, truncation, out);
      }
      for (int l = 0; l < n; ++l) {
        float* s = sum + l * plane + p;
        float* m = from_below + l * cp;
        Store<kFull>(s, Load<kFull>(s, count) + Load<kFull>(m, count), count);
        if (y > 0) Store<kFull>(m, out[l], count);
      }
    });
    // Row y's sums are final and its beliefs have been read: its cross message can replace
    // the one the sweep read (still in cache). After the whole row, so that no send reads a
    // cross message already replaced.
    if (a.cross != nullptr) {
      ForGroups(row + x0, row + x1, [&](auto whole, size_t p, int count) {
        CrossGroup<kN, kPlain, decltype(whole)::value>(*a.cross, p, count);
      });
    }
  }
}

// SAD of 128-byte descriptors: a's bytes stay in registers for the whole row.
void DistancesEntry(const bp_kernels::DistanceArgs& args) {
#if defined(RIVAGE_BP_PORTABLE)
  for (int k = 0; k < args.count; ++k) {
    const unsigned char* b = args.b + k * 128;
    int sum = 0;
    for (int i = 0; i < 128; ++i) sum += args.a[i] > b[i] ? args.a[i] - b[i] : b[i] - args.a[i];
    args.out[k * args.out_stride] = static_cast<unsigned short>(sum);
  }
#elif RIVAGE_BP_LANES >= 8
  __m256i a[4];
  for (int i = 0; i < 4; ++i)
    a[i] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(args.a) + i);
  for (int k = 0; k < args.count; ++k) {
    const __m256i* b = reinterpret_cast<const __m256i*>(args.b + k * 128);
    __m256i acc = _mm256_sad_epu8(a[0], _mm256_loadu_si256(b));
    for (int i = 1; i < 4; ++i)
      acc = _mm256_add_epi64(acc, _mm256_sad_epu8(a[i], _mm256_loadu_si256(b + i)));
    const __m128i s = _mm_add_epi64(_mm256_castsi256_si128(acc), _mm256_extracti128_si256(acc, 1));
    args.out[k * args.out_stride] =
        static_cast<unsigned short>(_mm_cvtsi128_si32(s) + _mm_extract_epi16(s, 4));
  }
#else
  __m128i a[8];
  for (int i = 0; i < 8; ++i) a[i] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(args.a) + i);
  for (int k = 0; k < args.count; ++k) {
    const __m128i* b = reinterpret_cast<const __m128i*>(args.b + k * 128);
    __m128i acc = _mm_sad_epu8(a[0], _mm_loadu_si128(b));
    for (int i = 1; i < 8; ++i)
      acc = _mm_add_epi64(acc, _mm_sad_epu8(a[i], _mm_loadu_si128(b + i)));
    args.out[k * args.out_stride] =
        static_cast<unsigned short>(_mm_cvtsi128_si32(acc) + _mm_extract_epi16(acc, 4));
  }
#endif
}

// One tile in registers (AVX2 and AVX-512: 8 × 8 with unpacks, shuffles and lane swaps;
// SSE2: 4 × 4; portable: element by element), the edges element by element.
void TransposeEntry(const float* src, int w, int h, size_t ss, float* dst, size_t ds) {
  constexpr int kTile = RIVAGE_BP_LANES >= 8 ? 8 : 4;
  int y = 0;
  for (; y + kTile <= h; y += kTile) {
    int x = 0;
    for (; x + kTile <= w; x += kTile) {
      const float* s = src + y * ss + x;
      float* d = dst + x * ds + y;
#if defined(RIVAGE_BP_PORTABLE)
      for (int i = 0; i < kTile; ++i) {
        for (int j = 0; j < kTile; ++j) d[j * ds + i] = s[i * ss + j];
      }
#elif RIVAGE_BP_LANES >= 8
      __m256 r[8], t[8], u[8];
      for (int i = 0; i < 8; ++i) r[i] = _mm256_loadu_ps(s + i * ss);
      for (int i = 0; i < 8; i += 2) {
        t[i] = _mm256_unpacklo_ps(r[i], r[i + 1]);
        t[i + 1] = _mm256_unpackhi_ps(r[i], r[i + 1]);
      }
      for (int i = 0; i < 8; i += 4) {
        u[i] = _mm256_shuffle_ps(t[i], t[i + 2], 0x44);
        u[i + 1] = _mm256_shuffle_ps(t[i], t[i + 2], 0xee);
        u[i + 2] = _mm256_shuffle_ps(t[i + 1], t[i + 3], 0x44);
        u[i + 3] = _mm256_shuffle_ps(t[i + 1], t[i + 3], 0xee);
      }
      for (int i = 0; i < 4; ++i) {
        _mm256_storeu_ps(d + i * ds, _mm256_permute2f128_ps(u[i], u[i + 4], 0x20));
        _mm256_storeu_ps(d + (i + 4) * ds, _mm256_permute2f128_ps(u[i], u[i + 4], 0x31));
      }
#else
      __m128 r0 = _mm_loadu_ps(s), r1 = _mm_loadu_ps(s + ss), r2 = _mm_loadu_ps(s + 2 * ss),
             r3 = _mm_loadu_ps(s + 3 * ss);
      _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
      _mm_storeu_ps(d, r0);
      _mm_storeu_ps(d + ds, r1);
      _mm_storeu_ps(d + 2 * ds, r2);
      _mm_storeu_ps(d + 3 * ds, r3);
#endif
    }
    for (; x < w; ++x) {
      for (int k = 0; k < kTile; ++k) dst[x * ds + y + k] = src[(y + k) * ss + x];
    }
  }
  for (; y < h; ++y) {
    for (int x = 0; x < w; ++x) dst[x * ds + y] = src[y * ss + x];
  }
}

// Dense SIFT normalisation, kL pixels at once: each lane performs the scalar definition's
// operations (dense_sift.cc's history: L2 norm, clip at 0.2 after scaling by
// 1/max(norm, floor), renormalise to min(1, norm/floor)·255) in its order. The lanes overlap
// the two long chains of sums, which bound the scalar code.
void DescribeRowEntry(const bp_kernels::DescribeArgs& a) {
  constexpr int kDims = 128;
  const int w = a.width;
  const V floor_norm = Splat(a.norm_floor);
  V desc[kDims];
  for (int x = 0; x < w; x += kL) {
    const int count = MinInt(kL, w - x);
    const bool inside = count == kL && x + a.offset[0] >= 0 && x + kL - 1 + a.offset[3] < w;
    V n2 = Splat(0.0f);
    for (int k = 0; k < kDims; ++k) {
      const int j = k / 32, i = k / 8 % 4, b = k % 8;
      const float* row = a.rows[j][b];
      if (inside) {
        desc[k] = Load<true>(row + x + a.offset[i], kL);
      } else {  // clamped reads at the image's edges
        V v = {};
        for (int l = 0; l < count; ++l) v[l] = row[MaxInt(0, MinInt(w - 1, x + l + a.offset[i]))];
        desc[k] = v;
      }
      n2 += desc[k] * desc[k];
    }
    V norm;
    for (int l = 0; l < kL; ++l) norm[l] = __builtin_sqrtf(n2[l]);
    const V scale = 1.0f / (norm < floor_norm ? floor_norm : norm);
    V c2 = Splat(0.0f);
    for (int k = 0; k < kDims; ++k) {
      desc[k] = Min(desc[k] * scale, Splat(0.2f));
      c2 += desc[k] * desc[k];
    }
    V root;
    for (int l = 0; l < kL; ++l) root[l] = __builtin_sqrtf(c2[l]);
    const V ratio = norm / floor_norm;
    const V out_scale = c2 > 0 ? 255.0f * Min(Splat(1.0f), ratio) / root : Splat(0.0f);
    for (int k = 0; k < kDims; ++k) {
      const VI byte = __builtin_convertvector(Min(Splat(255.0f), desc[k] * out_scale + 0.5f), VI);
      for (int l = 0; l < count; ++l) {
        a.out[static_cast<size_t>(x + l) * kDims + k] = static_cast<unsigned char>(byte[l]);
      }
    }
  }
}

// DualLayerEnergy's terms for the kL pixels of row y from column x (count of them, inside the
// row), as EnergyEntry describes: the lanes past `count`, and the horizontal term of the row's
// last pixel, add 0.
template <bool kFull>
inline VI Displacement(const int* centre, const int* label, size_t p, int count, int radius) {
  const VI c = centre != nullptr ? LoadI<kFull>(centre + p, count) : SplatI(0);
  return c + LoadI<kFull>(label + p, count) - radius;
}
inline V Smooth(VI a, VI b, V alpha, V truncation) {
  return Min(alpha * ToFloat(AbsI(a - b)), truncation);
}
typedef double VD __attribute__((vector_size(kL * sizeof(double))));
template <bool kFull>
inline void EnergyGroup(const bp_kernels::EnergyArgs& a, int y, int x, int count, VD sum[4]) {
  const int w = a.width, r = a.radius;
  const size_t p = static_cast<size_t>(y) * w + x, plane = a.data.plane;
  VI lanes;
  for (int l = 0; l < kL; ++l) lanes[l] = l;
  const VI inside = lanes < count;
  const VI lu = LoadI<kFull>(a.label_u + p, count), lv = LoadI<kFull>(a.label_v + p, count);
  const VI u = Displacement<kFull>(a.centre_u, a.label_u, p, count, r);
  const VI v = Displacement<kFull>(a.centre_v, a.label_v, p, count, r);
  V c = {};
  for (int l = 0; l < count; ++l) {
    c[l] = a.data.cost[static_cast<size_t>(lv[l] * a.n + lu[l]) * plane + p + l];
  }
  const V weight = a.data.weight != nullptr ? Load<kFull>(a.data.weight + p, count) : Splat(1.0f);
  const V zero = Splat(0.0f);
  const V data = weight * (Splat(a.data.cap) < c ? Splat(a.data.cap) : c);
  const V self = Splat(a.eta) * ToFloat(AbsI(u) + AbsI(v));
  sum[0] += __builtin_convertvector(inside ? data : zero, VD);
  sum[1] += __builtin_convertvector(inside ? self : zero, VD);
  const V alpha = Splat(a.alpha), truncation = Splat(a.truncation);
  // The right neighbours: whole loads only where the group ends before the row does.
  const int right = x + count < w ? count : count - 1;
  if (right > 0) {
    VI u1, v1;
    if (kFull && right == kL) {
      u1 = Displacement<true>(a.centre_u, a.label_u, p + 1, kL, r);
      v1 = Displacement<true>(a.centre_v, a.label_v, p + 1, kL, r);
    } else {
      u1 = Displacement<false>(a.centre_u, a.label_u, p + 1, right, r);
      v1 = Displacement<false>(a.centre_v, a.label_v, p + 1, right, r);
    }
    const V t = Smooth(u, u1, alpha, truncation) + Smooth(v, v1, alpha, truncation);
    sum[2] += __builtin_convertvector(lanes < right ? t : zero, VD);
  }
  if (y + 1 < a.height) {
    const VI u1 = Displacement<kFull>(a.centre_u, a.label_u, p + w, count, r);
    const VI v1 = Displacement<kFull>(a.centre_v, a.label_v, p + w, count, r);
    const V t = Smooth(u, u1, alpha, truncation) + Smooth(v, v1, alpha, truncation);
    sum[3] += __builtin_convertvector(inside ? t : zero, VD);
  }
}

void EnergyEntry(const bp_kernels::EnergyArgs& a, int y0, int y1, double acc[4]) {
  VD sum[4] = {};
  for (int y = y0; y < y1; ++y) {
    int x = 0;
    for (; x + kL < a.width; x += kL) EnergyGroup<true>(a, y, x, kL, sum);
    // The last group partial, even when whole: no load reaches past the row.
    EnergyGroup<false>(a, y, x, a.width - x, sum);
  }
  for (int i = 0; i < 4; ++i) {
    for (int l = 0; l < kL; ++l) acc[i] += sum[i][l];
  }
}

// GroupArgs' D of one fine value, and the group's rounding, as GroupProblem defines them.
inline float GroupTerm(const bp_kernels::GroupArgs& a, const unsigned short* row,
                       const float* weight, int q) {
  const float c = row[q];
  const float d = a.cap < c ? a.cap : c;
  return weight != nullptr ? weight[q] * d : d;
}
inline unsigned short GroupRound(float sum, float group_weight) {
  const float t = sum / group_weight + 0.5f;
  // std::min(65535.0f, std::floor(t)): 65535 for NaN and infinity too.
  return static_cast<unsigned short>(t < 65535.0f ? __builtin_floorf(t) : 65535.0f);
}

void GroupRowEntry(const bp_kernels::GroupArgs& a) {
  int x = 0;
  // Whole groups of kL outputs while both columns of each lie inside the row: the fine pairs
  // (2x, 2x + 1) loaded as 32-bit (costs) and 64-bit (weights) lanes and split.
  typedef unsigned int VU32 __attribute__((vector_size(kL * sizeof(unsigned int))));
  typedef unsigned long long VU64 __attribute__((vector_size(kL * sizeof(unsigned long long))));
  const V cap = Splat(a.cap);
  // D of columns 2x (even) and 2x + 1 (odd) of a fine row, for kL outputs from x0.
  const auto pair_terms = [&](const unsigned short* row, const float* weight, int x0, V* even,
                              V* odd) {
    VU32 c;
    __builtin_memcpy(&c, row + 2 * x0, sizeof(c));
    const V ce = __builtin_convertvector(c & 0xffffu, V), co = __builtin_convertvector(c >> 16, V);
    *even = cap < ce ? cap : ce;
    *odd = cap < co ? cap : co;
    if (weight == nullptr) return;
    VU64 wv;
    __builtin_memcpy(&wv, weight + 2 * x0, sizeof(wv));
    const VU32 lo = __builtin_convertvector(wv & 0xffffffffull, VU32);
    const VU32 hi = __builtin_convertvector(wv >> 32, VU32);
    V we, wo;
    __builtin_memcpy(&we, &lo, sizeof(V));
    __builtin_memcpy(&wo, &hi, sizeof(V));
    *even = we * *even;
    *odd = wo * *odd;
  };
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__  // the splits take the even value from the low half
  for (; x + kL <= a.fine_width / 2; x += kL) {
    V e, o;
    pair_terms(a.row0, a.weight0, x, &e, &o);
    V sum = Splat(0.0f) + e;
    sum = sum + o;
    if (a.row1 != nullptr) {
      pair_terms(a.row1, a.weight1, x, &e, &o);
      sum = sum + e;
      sum = sum + o;
    }
    const V t = sum / Load<true>(a.group_weight + x, kL) + 0.5f;
    const V big = Splat(65535.0f);
    // Truncation is the floor for the t >= 0 met here (costs and weights are not negative).
    const VI rounded = __builtin_convertvector(t < big ? t : big, VI);
    for (int l = 0; l < kL; ++l) a.out[x + l] = static_cast<unsigned short>(rounded[l]);
  }
#endif
  for (; x < a.width; ++x) {
    const int q = 2 * x;
    const bool two_cols = q + 1 < a.fine_width;
    float sum = 0.0f;
    sum += GroupTerm(a, a.row0, a.weight0, q);
    if (two_cols) sum += GroupTerm(a, a.row0, a.weight0, q + 1);
    if (a.row1 != nullptr) {
      sum += GroupTerm(a, a.row1, a.weight1, q);
      if (two_cols) sum += GroupTerm(a, a.row1, a.weight1, q + 1);
    }
    a.out[x] = GroupRound(sum, a.group_weight[x]);
  }
}

void SpreadRowEntry(const float* in, float* out, int width) {
  int x = width;
  // The odd tail one by one, then blocks of 2·kL from the end down, each block's input loaded
  // before its output is stored (they may overlap when out is close after in).
  if (x % 2 != 0) {
    --x;
    out[x] = in[x / 2];
  }
  while (x >= 2 * kL) {
    x -= 2 * kL;
    const V v = Load<true>(in + x / 2, kL);
    V lo, hi;
    for (int l = 0; l < kL; ++l) {
      lo[l] = v[l / 2];
      hi[l] = v[(l + kL) / 2];
    }
    Store<true>(out + x + kL, hi, kL);
    Store<true>(out + x, lo, kL);
  }
  while (x > 0) {
    x -= 2;
    const float value = in[x / 2];
    out[x + 1] = value;
    out[x] = value;
  }
}

// Run-time label count → compile-time one (unrolled loops) for the windows the defaults use:
// SIFT Flow 21 / 9 / 7 / 5, the scene score 11 / 5; other counts take the generic path.
template <template <int> class F, typename... Args>
inline void Dispatch(int n, Args&&... args) {
  switch (n) {
    case 5:
      return F<5>::Run(args...);
    case 7:
      return F<7>::Run(args...);
    case 9:
      return F<9>::Run(args...);
    case 11:
      return F<11>::Run(args...);
    case 21:
      return F<21>::Run(args...);
    default:
      return F<0>::Run(args...);
  }
}

template <int kN>
struct SweepF {
  static void Run(const bp_kernels::SweepArgs& a, int x0, int x1) {
    a.cross != nullptr && !IsPlain(a.cross->data) ? SweepT<kN, false>(a, x0, x1)
                                                  : SweepT<kN, true>(a, x0, x1);
  }
};
template <int kN>
struct BeliefF {
  static void Run(const bp_kernels::BeliefArgs& a, size_t p0, size_t p1) { BeliefT<kN>(a, p0, p1); }
};
template <int kN>
struct CrossF {
  static void Run(const bp_kernels::CrossArgs& a, size_t p0, size_t p1) {
    IsPlain(a.data) ? CrossT<kN, true>(a, p0, p1) : CrossT<kN, false>(a, p0, p1);
  }
};
void SweepEntry(const bp_kernels::SweepArgs& a, int x0, int x1) {
  Dispatch<SweepF>(a.n, a, x0, x1);
}
void BeliefEntry(const bp_kernels::BeliefArgs& a, size_t p0, size_t p1) {
  Dispatch<BeliefF>(a.n, a, p0, p1);
}
void CrossEntry(const bp_kernels::CrossArgs& a, size_t p0, size_t p1) {
  Dispatch<CrossF>(a.n, a, p0, p1);
}

// This build's table: bp_kernels_<isa>.cc returns it under the build's name.
const bp_kernels::Kernels& KernelTable(const char* name) {
  static const bp_kernels::Kernels kernels{name,           kL,
                                           SweepEntry,     BeliefEntry,
                                           CrossEntry,     DistancesEntry,
                                           TransposeEntry, DescribeRowEntry,
                                           EnergyEntry,    GroupRowEntry,
                                           SpreadRowEntry};
  return kernels;
}
}  // namespace
