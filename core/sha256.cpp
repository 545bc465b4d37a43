#include "core/sha256.h"

#include <openssl/evp.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "core/regular_file.h"

namespace cc {

namespace {

std::string hex_of(const unsigned char* digest, unsigned int size) {
    std::string hex;
    hex.reserve(size * 2);
    static constexpr char kDigits[] = "0123456789abcdef";
    for (unsigned int i = 0; i < size; ++i) {
        hex += kDigits[digest[i] >> 4];
        hex += kDigits[digest[i] & 15];
    }
    return hex;
}

}  // namespace

std::string sha256_hex(std::string_view bytes) {
    std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
    unsigned int size = 0;
    if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &size, EVP_sha256(), nullptr) != 1) {
        throw std::runtime_error("SHA-256 failed");
    }
    return hex_of(digest.data(), size);
}

Sha256::Sha256() : md_(EVP_MD_CTX_new()) {
    if (!md_ || EVP_DigestInit_ex(md_, EVP_sha256(), nullptr) != 1) {
        EVP_MD_CTX_free(md_);
        throw std::runtime_error("SHA-256 failed");
    }
}

Sha256::~Sha256() {
    EVP_MD_CTX_free(md_);
}

void Sha256::add(std::string_view bytes) {
    if (EVP_DigestUpdate(md_, bytes.data(), bytes.size()) != 1) {
        throw std::runtime_error("SHA-256 failed");
    }
}

std::string Sha256::hex() {
    std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
    unsigned int size = 0;
    if (EVP_DigestFinal_ex(md_, digest.data(), &size) != 1) {
        throw std::runtime_error("SHA-256 failed");
    }
    return hex_of(digest.data(), size);
}

std::string read_file_bytes(const std::filesystem::path& file) {
    // One allocation of the file's size and one read: a stream buffer copied through an
    // ostringstream takes about 25 times longer on a 100 MB mesh.
    require_regular_file(file);
    std::ifstream in(file, std::ios::binary | std::ios::ate);
    if (!in) throw std::runtime_error(file.string() + ": cannot open for reading");
    const std::streamoff size = in.tellg();
    if (size < 0) throw std::runtime_error(file.string() + ": read error");
    std::string bytes(static_cast<std::size_t>(size), '\0');
    in.seekg(0);
    if (!in.read(bytes.data(), size) || in.gcount() != size) {
        throw std::runtime_error(file.string() + ": read error");
    }
    return bytes;
}

}  // namespace cc
