#pragma once
/// CSM_VECTOR_CLONES: builds a hot loop twice, for the x86-64 baseline (SSE2, two doubles per
/// instruction) and for AVX2 (four), and lets the loader pick the one the CPU runs, so a binary
/// built for any x86-64 machine uses the wider vectors where they exist. Both clones round every
/// operation alike (the micro library is compiled without fused multiply-adds), so results are
/// bit for bit the same on every CPU.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CSM_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CSM_VECTOR_CLONES
#endif
