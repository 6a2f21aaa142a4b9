// SSAO_VECTOR_CLONES: compile a function's loops for AVX-512 and AVX2 beside
// the baseline x86-64 (SSE2) and pick one at load time (GCC's target_clones;
// not under Clang or a sanitizer), so that the reference's own arithmetic and
// the metrics' filters vectorize as wide as the machine they run on allows.
// The clones make the same bits: the build passes -ffp-contract=off, so no
// clone fuses a multiply and an add.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) &&                             \
    !defined(__SANITIZE_ADDRESS__)
#define SSAO_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SSAO_VECTOR_CLONES
#endif
