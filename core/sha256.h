// SHA-256 of bytes and files (OpenSSL), used to stamp images and references with their inputs.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace cc {

std::string sha256_hex(std::string_view bytes);

// Reads the whole file; throws std::runtime_error naming the file when it cannot be read.
std::string read_file_bytes(const std::filesystem::path& file);

}  // namespace cc
