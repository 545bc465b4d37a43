#include "engine/sobol.h"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    !defined(CROSSCHECK_NO_LANE_CLONES)
#define CROSSCHECK_SOBOL_GFNI 1
#include <immintrin.h>
#endif

namespace cc {

CROSSCHECK_LANE_CLONES void scrambled_sobol_lanes_by_loop(SobolLanes& io) {
    // scrambled_sobol_point's operations on each lane; every lane, so the loop has a fixed count.
    for (int k = 0; k < kLanes; ++k) {
        const std::uint32_t index = owen_scramble(io.index[k], io.index_seed[k]);
        const std::uint32_t x = reverse_bits_32(laine_karras_permutation(index, io.x_seed[k]));
        const std::uint32_t y = reverse_bits_32(
            laine_karras_permutation(sobol_dimension_1_reversed(index), io.y_seed[k]));
        io.x[k] = x * 0x1.0p-32;
        io.y[k] = y * 0x1.0p-32;
    }
}

namespace {

#ifdef CROSSCHECK_SOBOL_GFNI
// The same with the 16 lanes in one AVX-512 register, where a reversal is two instructions: each
// byte's bits reversed by the affine map over GF(2) whose matrix is the reversal
// (0x8040201008040201), then each lane's four bytes by a shuffle. The processor has to have
// GFNI and AVX-512 BW (sobol_lanes_gfni_runs).
#define CROSSCHECK_SOBOL_GFNI_TARGET [[gnu::target("avx512f,avx512bw,avx512dq,avx512vl,gfni")]]
// GCC 12 warns of the unset source operand of its own AVX-512 intrinsics when they are inlined
// (_mm512_undefined_*: GCC bug 105593, fixed in GCC 13).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"

CROSSCHECK_SOBOL_GFNI_TARGET inline __m512i reversed_lanes(__m512i v) {
    const __m512i bits =
        _mm512_gf2p8affine_epi64_epi8(v, _mm512_set1_epi64(0x8040201008040201LL), 0);
    return _mm512_shuffle_epi8(bits,
                               _mm512_set4_epi32(0x0c0d0e0f, 0x08090a0b, 0x04050607, 0x00010203));
}

CROSSCHECK_SOBOL_GFNI_TARGET inline __m512i laine_karras_lanes(__m512i x, __m512i seed) {
    x = _mm512_add_epi32(x, seed);
    for (const std::uint32_t c : kLaineKarrasMultipliers) {
        x = _mm512_xor_si512(x, _mm512_mullo_epi32(x, _mm512_set1_epi32(static_cast<int>(c))));
    }
    return x;
}

CROSSCHECK_SOBOL_GFNI_TARGET inline __m512i superset_step(__m512i i, int shift,
                                                          std::uint32_t mask) {
    return _mm512_xor_si512(i, _mm512_and_si512(_mm512_srli_epi32(i, static_cast<unsigned>(shift)),
                                                _mm512_set1_epi32(static_cast<int>(mask))));
}

CROSSCHECK_SOBOL_GFNI_TARGET inline __m512i sobol_dimension_1_reversed_lanes(__m512i i) {
    i = superset_step(i, 1, 0x55555555U);
    i = superset_step(i, 2, 0x33333333U);
    i = superset_step(i, 4, 0x0f0f0f0fU);
    i = superset_step(i, 8, 0x00ff00ffU);
    return superset_step(i, 16, 0x0000ffffU);
}

CROSSCHECK_SOBOL_GFNI_TARGET inline void store_fractions(__m512i v, double* out) {
    const __m512d scale = _mm512_set1_pd(0x1.0p-32);
    _mm512_store_pd(out, _mm512_mul_pd(_mm512_cvtepu32_pd(_mm512_castsi512_si256(v)), scale));
    _mm512_store_pd(out + 8,
                    _mm512_mul_pd(_mm512_cvtepu32_pd(_mm512_extracti64x4_epi64(v, 1)), scale));
}

CROSSCHECK_SOBOL_GFNI_TARGET void sobol_lanes_gfni(SobolLanes& io) {
    static_assert(kLanes == 16);
    const __m512i i = _mm512_load_si512(io.index);
    const __m512i index =
        reversed_lanes(laine_karras_lanes(reversed_lanes(i), _mm512_load_si512(io.index_seed)));
    store_fractions(reversed_lanes(laine_karras_lanes(index, _mm512_load_si512(io.x_seed))), io.x);
    store_fractions(reversed_lanes(laine_karras_lanes(sobol_dimension_1_reversed_lanes(index),
                                                      _mm512_load_si512(io.y_seed))),
                    io.y);
}

#pragma GCC diagnostic pop

bool sobol_lanes_gfni_runs() {
    static const bool runs = __builtin_cpu_supports("gfni") && __builtin_cpu_supports("avx512f") &&
                             __builtin_cpu_supports("avx512bw") &&
                             __builtin_cpu_supports("avx512dq") &&
                             __builtin_cpu_supports("avx512vl");
    return runs;
}
#endif

}  // namespace

void scrambled_sobol_lanes(SobolLanes& io) {
#ifdef CROSSCHECK_SOBOL_GFNI
    if (sobol_lanes_gfni_runs()) {
        sobol_lanes_gfni(io);
        return;
    }
#endif
    scrambled_sobol_lanes_by_loop(io);
}

}  // namespace cc
