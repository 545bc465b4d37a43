// A file's bytes mapped read-only into memory: for large inputs (mesh files) read once, where
// copying them into a string would cost a fill and a copy of every byte.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace cc {

class MappedFile {
  public:
    // Throws std::runtime_error naming the file if it cannot be opened or mapped.
    explicit MappedFile(const std::filesystem::path& file);
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    std::string_view bytes() const { return {data_, size_}; }

  private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
};

}  // namespace cc
