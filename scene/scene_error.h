// The error of a bad input file: the file, the JSON path (RFC 6901 pointer; empty for the
// document root) and what was wrong. Scene files and bench results both report through it.
#pragma once

#include <stdexcept>
#include <string>

namespace cc {

class SceneError : public std::runtime_error {
  public:
    SceneError(std::string file, std::string json_path, std::string what)
        : std::runtime_error(file + ": " +
                             (json_path.empty() ? std::string("(document root)") : json_path) +
                             ": " + what),
          file_(std::move(file)),
          json_path_(std::move(json_path)) {}

    const std::string& file() const { return file_; }
    const std::string& json_path() const { return json_path_; }

  private:
    std::string file_;
    std::string json_path_;
};

}  // namespace cc
