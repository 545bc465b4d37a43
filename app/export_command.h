#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck export povray SCENE -o OUT.pov`
void add_export_command(CLI::App& app);

}  // namespace cc::app
