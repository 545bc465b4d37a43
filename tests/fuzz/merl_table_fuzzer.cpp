// libFuzzer target for MERL tables (scene/merl_table.h). A table is 34 992 012 bytes, beyond any
// input libFuzzer makes, so each input is read twice: as it is (the size check), and as the
// first bytes of a table-sized buffer, zeros after them, so that the dimensions and the entries
// the input covers are read. A table that reads must write back to the same bytes.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "scene/merl_table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    try {
        (void)cc::parse_merl_table(input);
    } catch (const cc::MerlTableError&) {
    }
    static std::string table(cc::kMerlFileBytes, '\0');
    static std::size_t dirty = 0;  // the bytes the previous input wrote
    std::memset(table.data(), 0, dirty);
    dirty = std::min(size, table.size());
    std::memcpy(table.data(), data, dirty);
    try {
        const cc::MerlTable t = cc::parse_merl_table(table);
        if (cc::merl_table_bytes(t) != table) std::abort();
        (void)cc::count_unmeasured(t);
    } catch (const cc::MerlTableError&) {
    }
    return 0;
}
