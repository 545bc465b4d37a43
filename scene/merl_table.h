// MERL's measured isotropic BRDF files (Matusik, Pfister, Brand & McMillan, "A Data-Driven
// Reflectance Model", SIGGRAPH 2003; the layout of the MERL BRDF database's files):
//   three int32 dimensions, 90 × 90 × 180 (θ_half, θ_diff, φ_diff), little-endian;
//   then three channels R, G, B, each 90·90·180 doubles, cell (i, j, k) at (i·90 + j)·180 + k;
//   channel c's f_r (sr⁻¹) is the stored value times scale_c = (1/1500, 1.15/1500, 1.66/1500);
//   a negative stored value marks an entry that was not measured.
// The cell coordinates and the lookup are the engine's (engine/measured.h); this is the file.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/huge_page_allocator.h"

namespace cc {

inline constexpr int kMerlThetaHalf = 90;
inline constexpr int kMerlThetaDiff = 90;
inline constexpr int kMerlPhiDiff = 180;
inline constexpr std::size_t kMerlCells =
    std::size_t{kMerlThetaHalf} * kMerlThetaDiff * kMerlPhiDiff;
inline constexpr std::size_t kMerlFileBytes = 3 * 4 + 3 * kMerlCells * 8;
// The published per-channel scale factors.
inline constexpr std::array<double, 3> kMerlScale = {1.0 / 1500, 1.15 / 1500, 1.66 / 1500};

inline constexpr std::size_t merl_cell(int i, int j, int k) {
    return (std::size_t(i) * kMerlThetaDiff + std::size_t(j)) * kMerlPhiDiff + std::size_t(k);
}

struct MerlTable {
    // The stored values as the file holds them (unscaled), interleaved: cell·3 + channel. 35 MB,
    // in huge pages (core/huge_page_allocator.h).
    using Values = std::vector<double, HugePageAllocator<double>>;
    Values stored = Values(3 * kMerlCells, 0.0);
    double value(std::size_t cell, int channel) const { return stored[3 * cell + channel]; }
};

// What is wrong with a table's bytes: the offending index and value when there is one.
class MerlTableError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Every check: the size, the three dimensions, every value finite. Negative values are kept
// (unmeasured). Throws MerlTableError naming the offending dimension or entry (its channel and
// cell) and its value.
MerlTable parse_merl_table(std::string_view bytes);

// The file's bytes.
std::string merl_table_bytes(const MerlTable& table);

// Writes the file atomically (core/atomic_file.h).
void write_merl_table(const MerlTable& table, const std::filesystem::path& file);

// Negative (unmeasured) stored values.
std::size_t count_unmeasured(const MerlTable& table);

}  // namespace cc
