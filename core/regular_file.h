// Every file crosscheck reads is checked to be a regular file before it is opened: opening a FIFO
// blocks until a writer comes, and a device (/dev/zero) or a directory never ends or fails late.
// docs/bad-input.md, "Files that are not regular files".
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace cc {

struct NotRegularFile : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Throws NotRegularFile ("<file>: is a FIFO, expected a regular file") when `file` exists and is
// anything but a regular file (a symbolic link is followed). A missing file is left to the open
// that follows, which names it as its caller words it.
void require_regular_file(const std::filesystem::path& file);

// "a FIFO", "a directory", "a character device", … for a message.
std::string file_kind_name(std::filesystem::file_type type);

}  // namespace cc
