#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck render SCENE -o OUT [--spp N] [--threads N]`
void add_render_command(CLI::App& app);

}  // namespace cc::app
