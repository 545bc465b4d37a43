#pragma once

#include <filesystem>
#include <string>

namespace cc {

// A fresh temporary folder, removed with everything in it when this goes out of scope.
class WorkDir {
  public:
    explicit WorkDir(const std::string& purpose);
    ~WorkDir();
    WorkDir(const WorkDir&) = delete;
    WorkDir& operator=(const WorkDir&) = delete;

    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

}  // namespace cc
