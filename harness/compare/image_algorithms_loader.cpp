#include <dlfcn.h>

#include <stdexcept>
#include <string>

#include "harness/compare/image_algorithms.h"

namespace cc {
namespace {

std::filesystem::path library_path() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) throw std::runtime_error("cannot locate the running executable: " + ec.message());
    return exe.parent_path().parent_path() / "lib" / "libcrosscheck_oiio.so";
}

const ImageAlgorithms& load() {
    const auto path = library_path();
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        throw std::runtime_error(path.string() +
                                 ": cannot load OpenImageIO's algorithms: " + ::dlerror());
    }
    using Entry = const ImageAlgorithms* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "crosscheck_image_algorithms"));
    if (!entry) throw std::runtime_error(path.string() + ": no crosscheck_image_algorithms");
    return *entry();  // the library stays loaded until the process ends
}

}  // namespace

const ImageAlgorithms& image_algorithms() {
    static const ImageAlgorithms& algorithms = load();
    return algorithms;
}

}  // namespace cc
