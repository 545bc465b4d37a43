#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace cc {

std::filesystem::path temporary_sibling(const std::filesystem::path& file) {
    static std::atomic<unsigned> counter{0};
    const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    return dir / ("." + file.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                  std::to_string(counter++) + file.extension().string());
}

void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& target) {
    std::error_code ec;
    std::filesystem::rename(tmp, target, ec);
    if (ec) {
        const std::string reason = ec.message();  // before remove() reuses ec
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(target.string() + ": cannot replace the file: " + reason);
    }
}

void write_text_file(const std::filesystem::path& file, std::string_view text) {
    const auto tmp = temporary_sibling(file);
    {
        std::ofstream out(tmp, std::ios::binary);
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.flush();
        if (!out) {
            out.close();
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            throw std::runtime_error(file.string() + ": cannot write");
        }
    }
    commit_file(tmp, file);
}

}  // namespace cc
