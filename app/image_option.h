// The check of an option naming an image crosscheck writes: engine/image_io writes .exr and
// .png only, so any other name is bad input (exit 2) before any work is done.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "image/image_io.h"

namespace cc::app {

inline CLI::Validator writable_image() {
    return CLI::Validator(
        [](const std::string& file) {
            return writable_image_extension(file)
                       ? std::string()
                       : "got " + file + ", expected a file name ending in .exr or .png";
        },
        "FILE.exr|FILE.png");
}

}  // namespace cc::app
