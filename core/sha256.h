// SHA-256 of bytes and files (OpenSSL), used to stamp images and references with their inputs.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

struct evp_md_ctx_st;

namespace cc {

std::string sha256_hex(std::string_view bytes);

// The same over bytes given in pieces: Sha256 s; s.add(a); s.add(b); s.hex() is
// sha256_hex(a + b) without the concatenated copy.
class Sha256 {
  public:
    Sha256();
    ~Sha256();
    Sha256(const Sha256&) = delete;
    Sha256& operator=(const Sha256&) = delete;
    void add(std::string_view bytes);
    std::string hex();

  private:
    evp_md_ctx_st* md_;  // OpenSSL's EVP_MD_CTX
};

// Reads the whole file; throws std::runtime_error naming the file when it cannot be read.
std::string read_file_bytes(const std::filesystem::path& file);

}  // namespace cc
