#include "scene/merl_table.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "core/atomic_file.h"
#include "scene/limits.h"

namespace cc {

static_assert(std::endian::native == std::endian::little,
              "MERL files are little-endian; this reader copies their bytes as they are");

namespace {

constexpr std::array<std::int32_t, 3> kDims = {kMerlThetaHalf, kMerlThetaDiff, kMerlPhiDiff};
constexpr std::array<const char*, 3> kChannelNames = {"R", "G", "B"};

std::string format_double(double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

}  // namespace

MerlTable parse_merl_table(std::string_view bytes) {
    if (bytes.size() != kMerlFileBytes) {
        throw MerlTableError("a MERL table has " + std::to_string(kMerlFileBytes) +
                             " bytes (3 int32 dimensions 90 90 180, then 3 x 1458000 doubles); "
                             "this file has " +
                             std::to_string(bytes.size()));
    }
    std::array<std::int32_t, 3> dims{};
    std::memcpy(dims.data(), bytes.data(), sizeof dims);
    if (dims != kDims) {
        throw MerlTableError("dimensions " + std::to_string(dims[0]) + " " +
                             std::to_string(dims[1]) + " " + std::to_string(dims[2]) +
                             ", expected 90 90 180 (theta_half, theta_diff, phi_diff)");
    }
    MerlTable table;
    const char* data = bytes.data() + sizeof dims;
    for (int c = 0; c < 3; ++c) {
        for (std::size_t cell = 0; cell < kMerlCells; ++cell) {
            double v = 0;
            std::memcpy(&v, data + (c * kMerlCells + cell) * sizeof(double), sizeof v);
            // Negative entries are unmeasured and read as 0; a large one would overflow the
            // pixels it lights (scene/limits.h).
            if (!std::isfinite(v) || v > kMaxTabulated) {
                const std::size_t k = cell % kMerlPhiDiff, j = cell / kMerlPhiDiff % kMerlThetaDiff,
                                  i = cell / (kMerlPhiDiff * kMerlThetaDiff);
                throw MerlTableError(std::string("entry ") + std::to_string(c * kMerlCells + cell) +
                                     " (channel " + kChannelNames[c] + ", theta_half " +
                                     std::to_string(i) + ", theta_diff " + std::to_string(j) +
                                     ", phi_diff " + std::to_string(k) + ") is " +
                                     format_double(v) + ", expected a finite number <= 1e15");
            }
            table.stored[3 * cell + c] = v;
        }
    }
    return table;
}

std::string merl_table_bytes(const MerlTable& table) {
    std::string bytes(kMerlFileBytes, '\0');
    std::memcpy(bytes.data(), kDims.data(), sizeof kDims);
    char* data = bytes.data() + sizeof kDims;
    for (int c = 0; c < 3; ++c) {
        for (std::size_t cell = 0; cell < kMerlCells; ++cell) {
            const double v = table.stored[3 * cell + c];
            std::memcpy(data + (c * kMerlCells + cell) * sizeof(double), &v, sizeof v);
        }
    }
    return bytes;
}

void write_merl_table(const MerlTable& table, const std::filesystem::path& file) {
    write_text_file(file, merl_table_bytes(table));  // binary-safe, write-then-rename
}

std::size_t count_unmeasured(const MerlTable& table) {
    std::size_t n = 0;
    for (const double v : table.stored) n += v < 0;
    return n;
}

}  // namespace cc
