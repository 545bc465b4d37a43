// The Monte Carlo numbers of sampled pixels: Owen-scrambled Sobol points, padded by pairs of
// dimensions (Burley 2020, "Practical Hash-based Owen Scrambling", JCGT 9(4), §§3–5; the
// scramble is Laine and Karras' hash permutation, 2011, with Burley's constants).
//
// A pixel's samples are numbered 0, 1, 2, … (sample i of sub-pixel s of n samples each is
// s·n + i), and each sample asks for pairs of numbers by dimension pair d = 0, 1, 2, …. Pair d
// of sample i is the first two dimensions of the Sobol (0,2)-sequence at index π_d(i), each
// coordinate Owen-scrambled:
//   (x, y) = (O_{d,0}(S_0(π_d(i))), O_{d,1}(S_1(π_d(i)))) · 2⁻³²,
// S_0 the van der Corput radical inverse, S_1 Sobol's second dimension (direction numbers
// v_{k+1} = v_k ⊕ (v_k ≫ 1), v_0 = 2³¹), O a nested uniform (Owen) scramble in base 2 and π_d
// the same scramble applied to the index (a shuffle that keeps every aligned block of 2^m
// indices a block). Every seed is a hash of (pixel seed, d, coordinate), so:
//   - each point is uniform on [0, 1)² over the seeds (an Owen scramble maps a fixed point to a
//     uniform one), so an average over any set of samples is unbiased;
//   - for each pair, the first 2^m samples, and every aligned block of 2^m, are a (0, m, 2)-net:
//     each dyadic box of area 2^−m holds one point (the sub-pixel's block of n = 2^m samples,
//     and the pixel's N²·n samples together);
//   - pairs are decorrelated from one another by their independent shuffles (padding), as
//     Cycles pads its PMJ02 pairs.
// Debian 12's libraries have the unscrambled sequence (Boost.Random's boost::random::sobol,
// GSL's gsl_qrng_sobol) but neither scrambles, and both step through the sequence in order,
// where a pixel needs random access by index and dimension; the two dimensions used here are a
// loop each, checked against Joe and Kuo's direction numbers in tests/engine/sobol_test.cpp.
#pragma once

#include <array>
#include <cstdint>

#include "engine/lanes.h"
#include "engine/sampling.h"

namespace cc {

// i's 32 bits in reverse order.
constexpr std::uint32_t reverse_bits_32(std::uint32_t i) {
    i = (i << 16) | (i >> 16);
    i = ((i & 0x00ff00ffU) << 8) | ((i & 0xff00ff00U) >> 8);
    i = ((i & 0x0f0f0f0fU) << 4) | ((i & 0xf0f0f0f0U) >> 4);
    i = ((i & 0x33333333U) << 2) | ((i & 0xccccccccU) >> 2);
    return ((i & 0x55555555U) << 1) | ((i & 0xaaaaaaaaU) >> 1);
}

// Sobol's first two dimensions at index i, as 32-bit fractions.
constexpr std::uint32_t sobol_dimension_0(std::uint32_t i) {
    return reverse_bits_32(i);
}
// Sobol's second dimension by its direction numbers, one bit of i at a time.
constexpr std::uint32_t sobol_dimension_1_by_bits(std::uint32_t i) {
    std::uint32_t x = 0;
    for (std::uint32_t v = 1U << 31; i != 0; i >>= 1, v ^= v >> 1) {
        if (i & 1U) x ^= v;
    }
    return x;
}

// The same a byte of i at a time: the point is linear in i's bits over GF(2), so it is the xor
// of one table entry per byte (4 KB of tables, built at compile time). `reversed`: the point's
// bits in reverse order (a bit permutation, so linear too), as owen_scramble reads it.
struct SobolByteTables {
    std::uint32_t entry[4][256];
};
constexpr SobolByteTables make_sobol_byte_tables(bool reversed) {
    SobolByteTables t{};
    for (std::uint32_t b = 0; b < 4; ++b) {
        for (std::uint32_t v = 0; v < 256; ++v) {
            const std::uint32_t x = sobol_dimension_1_by_bits(v << (8 * b));
            t.entry[b][v] = reversed ? reverse_bits_32(x) : x;
        }
    }
    return t;
}
inline constexpr SobolByteTables kSobolByteTables = make_sobol_byte_tables(false);
inline constexpr SobolByteTables kSobolReversedByteTables = make_sobol_byte_tables(true);

inline std::uint32_t sobol_by_tables(const SobolByteTables& tables, std::uint32_t i) {
    const auto& t = tables.entry;
    return t[0][i & 0xffU] ^ t[1][(i >> 8) & 0xffU] ^ t[2][(i >> 16) & 0xffU] ^ t[3][i >> 24];
}
inline std::uint32_t sobol_dimension_1(std::uint32_t i) {
    return sobol_by_tables(kSobolByteTables, i);
}
// The reversed point, reverse(S_1(i)), without tables, for lanes (a table read per lane would be
// a gather): v_k has bit 31 − m where the binomial C(k, m) is odd, that is where m's bits are
// among k's (Lucas' theorem), so bit m of the reversed point is the parity of i's bits at the
// positions k ⊇ m, a sum over supersets taken one bit of the position at a time.
constexpr std::uint32_t sobol_dimension_1_reversed(std::uint32_t i) {
    i ^= (i >> 1) & 0x55555555U;
    i ^= (i >> 2) & 0x33333333U;
    i ^= (i >> 4) & 0x0f0f0f0fU;
    i ^= (i >> 8) & 0x00ff00ffU;
    i ^= (i >> 16) & 0x0000ffffU;
    return i;
}

// Laine and Karras' permutation of the bit-reversed value: each bit is flipped by a hash of the
// bits below it, so that, reversed, each bit of x is flipped by a function of the bits above it,
// which is Owen's nested uniform scramble in base 2 (Burley 2020, §3, constants of his listing).
// laine_karras_permutation works on the reversed value, owen_scramble on the value itself.
// Its four rounds' multipliers, shared with the lanes' form (engine/sobol.cpp).
inline constexpr std::array<std::uint32_t, 4> kLaineKarrasMultipliers = {0x6c50b47cU, 0xb82f1e52U,
                                                                         0xc7afe638U, 0x8d22f6e6U};
inline std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
    x += seed;
    for (const std::uint32_t c : kLaineKarrasMultipliers) x ^= x * c;
    return x;
}
inline std::uint32_t owen_scramble(std::uint32_t x, std::uint32_t seed) {
    return reverse_bits_32(laine_karras_permutation(reverse_bits_32(x), seed));
}

// The point (O_x(S_0(π(i))), O_y(S_1(π(i)))) of the header, π = owen_scramble(·, index_seed),
// as 32-bit fractions, with the reversals that cancel left out: S_0 is the reversal, so
// O_x(S_0(j)) = reverse(P(j + x_seed)), and reverse(S_1(j)) comes from reversed tables (four
// reversals where the definition has seven; tests/engine/sobol_test.cpp checks the two agree).
struct SobolPoint {
    std::uint32_t x, y;
};
inline SobolPoint scrambled_sobol_point(std::uint32_t i, std::uint32_t index_seed,
                                        std::uint32_t x_seed, std::uint32_t y_seed) {
    const std::uint32_t index = owen_scramble(i, index_seed);
    return {reverse_bits_32(laine_karras_permutation(index, x_seed)),
            reverse_bits_32(laine_karras_permutation(
                sobol_by_tables(kSobolReversedByteTables, index), y_seed))};
}

// scrambled_sobol_point of every lane at once, as fractions (the point's coordinates times
// 2⁻³², as PixelSequence::pair gives them): integer operations, so the same bits as one point
// at a time, in vector instructions (engine/lanes.h's clones), Sobol's second dimension by
// sobol_dimension_1_reversed. Lanes a caller leaves unset compute on whatever they hold.
struct SobolLanes {
    alignas(64) std::uint32_t index[kLanes], index_seed[kLanes], x_seed[kLanes], y_seed[kLanes];
    alignas(64) double x[kLanes], y[kLanes];
};
void scrambled_sobol_lanes(SobolLanes& io);
// The same as a loop over the lanes, vectorised by the compiler (engine/lanes.h's clones): what
// scrambled_sobol_lanes runs on a processor without GFNI and AVX-512, named for the tests.
void scrambled_sobol_lanes_by_loop(SobolLanes& io);

// 32 bits of a hash of (key, v).
inline std::uint32_t seed_hash(std::uint64_t key, std::uint64_t v) {
    return static_cast<std::uint32_t>(splitmix64(mix_key(key, v)) >> 32);
}

// One pixel's sequence: the scrambles are hashes of its seed.
class PixelSequence {
  public:
    // The scrambles' seeds of the first pairs, hashed once per pixel sample rather than once per
    // number (a path of the Cornell box takes 12 pairs).
    static constexpr std::uint32_t kCachedPairs = 16;

    explicit PixelSequence(std::uint64_t pixel_seed = 0) : seed_(pixel_seed) {
        for (std::uint32_t d = 0; d < kCachedPairs; ++d) seeds_[d] = seeds_of(d);
    }

    // Pair d of sample i, in [0, 1)².
    Uniform2 pair(std::uint32_t i, std::uint32_t d) const {
        const Seeds s = seeds(d);
        const SobolPoint p = scrambled_sobol_point(i, s.index, s.x, s.y);
        return {p.x * 0x1.0p-32, p.y * 0x1.0p-32};
    }

    // Lane k of `lanes` set to pair d of sample i.
    void set_lane(SobolLanes& lanes, int k, std::uint32_t i, std::uint32_t d) const {
        const Seeds s = seeds(d);
        lanes.index[k] = i;
        lanes.index_seed[k] = s.index;
        lanes.x_seed[k] = s.x;
        lanes.y_seed[k] = s.y;
    }

  private:
    // The scrambles of pair d: of the index, of x and of y.
    struct Seeds {
        std::uint32_t index = 0, x = 0, y = 0;
    };
    Seeds seeds(std::uint32_t d) const { return d < kCachedPairs ? seeds_[d] : seeds_of(d); }
    Seeds seeds_of(std::uint32_t d) const {
        const std::uint64_t key = mix_key(seed_, d);
        return {seed_hash(key, 0), seed_hash(key, 1), seed_hash(key, 2)};
    }
    std::uint64_t seed_;
    std::array<Seeds, kCachedPairs> seeds_;
};

// Which sample of which pixel a camera ray is: its pixel's number y·W + x and its sub-pixel's
// number among the N² of the pixel (engine/integrator.cpp's render_tile).
struct PixelSample {
    std::uint32_t pixel = 0;
    std::uint32_t sub = 0;
};

// The numbers of one sample: sample `index` of a pixel's sequence, its pairs counted from
// `first_pair`.
struct SampleNumbers {
    PixelSequence sequence;
    std::uint32_t index = 0;
    std::uint32_t first_pair = 0;
    Uniform2 pair(std::uint32_t offset) const { return sequence.pair(index, first_pair + offset); }
};

// The sequence of a pixel under a scene seed.
inline PixelSequence pixel_sequence(std::uint64_t seed, const PixelSample& at) {
    return PixelSequence(splitmix64(mix_key(mix_key(seed, 0x50495845ULL), at.pixel)));
}

}  // namespace cc
