#include "core/sha256.h"

#include <gtest/gtest.h>

#include <string>

namespace cc {
namespace {

// The scene's inputs hash is taken in pieces (scene/scene_loader.cpp): it must be the digest of
// the pieces joined, which is what the references' provenance records.
TEST(Sha256, PiecesGiveTheDigestOfTheirConcatenation) {
    const std::string a = "{\"crosscheck_scene\": 3}";
    const std::string b(1, '\0');
    std::string c(1 << 20, 'x');
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = static_cast<char>(i * 131 % 251);
    Sha256 pieces;
    pieces.add(a);
    pieces.add(b);
    pieces.add(c);
    EXPECT_EQ(pieces.hex(), sha256_hex(a + b + c));
}

TEST(Sha256, NoPieceIsTheEmptyDigest) {
    Sha256 none;
    EXPECT_EQ(none.hex(), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

}  // namespace
}  // namespace cc
