#include "core/regular_file.h"

#include <system_error>

namespace cc {

std::string file_kind_name(std::filesystem::file_type type) {
    using std::filesystem::file_type;
    switch (type) {
        case file_type::regular:
            return "a regular file";
        case file_type::directory:
            return "a directory";
        case file_type::symlink:
            return "a symbolic link";
        case file_type::block:
            return "a block device";
        case file_type::character:
            return "a character device";
        case file_type::fifo:
            return "a FIFO";
        case file_type::socket:
            return "a socket";
        case file_type::not_found:
            return "missing";
        default:
            return "not a regular file";
    }
}

void require_regular_file(const std::filesystem::path& file) {
    std::error_code ec;
    // status() is stat(2): it never opens the file, so it cannot block on a FIFO.
    const auto type = std::filesystem::status(file, ec).type();
    if (type == std::filesystem::file_type::not_found || type == std::filesystem::file_type::none ||
        type == std::filesystem::file_type::regular) {
        return;
    }
    throw NotRegularFile(file.string() + ": is " + file_kind_name(type) +
                         ", expected a regular file");
}

}  // namespace cc
