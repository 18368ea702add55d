#pragma once

// Function multi-versioning (one copy per instruction set, picked at load time) exists for
// x86-64 only; elsewhere these expand to nothing and the plain code is compiled once.
#if defined(__x86_64__)
#define RIVAGE_CLONES_AVX2 __attribute__((target_clones("avx2", "default")))
// Plain loops over floats or bytes that gain from 16 lanes. x86-64-v4 brings fused
// multiply-adds: the files that use it are built with -ffp-contract=off, so that every clone
// computes the same bits.
#define RIVAGE_CLONES_AVX512 __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#define RIVAGE_CLONES_POPCNT __attribute__((target_clones("popcnt", "default")))
#else
#define RIVAGE_CLONES_AVX2
#define RIVAGE_CLONES_AVX512
#define RIVAGE_CLONES_POPCNT
#endif
