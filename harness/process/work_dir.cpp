#include "harness/process/work_dir.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace cc {

WorkDir::WorkDir(const std::string& purpose) {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("crosscheck-" + purpose + "-XXXXXX")).string();
    if (!::mkdtemp(pattern.data())) {
        throw std::runtime_error("cannot create a temporary folder: " +
                                 std::string(std::strerror(errno)));
    }
    path_ = pattern;
}

WorkDir::~WorkDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

}  // namespace cc
