// Write-then-rename: a reader never sees half a file, and a failed write leaves the target as it
// was. Used for every file crosscheck writes.
#pragma once

#include <filesystem>
#include <string_view>

namespace cc {

// A name beside `file`, unique to this process, with the same extension (so a reader that goes
// by the name finds the same format).
std::filesystem::path temporary_sibling(const std::filesystem::path& file);

// Renames `tmp` onto `target`; removes `tmp` and throws std::runtime_error if that fails.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& target);

// Writes text atomically; throws std::runtime_error naming the file on failure.
void write_text_file(const std::filesystem::path& file, std::string_view text);

}  // namespace cc
