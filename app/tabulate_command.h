#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck tabulate MODEL (--roughness R | --alpha A) -o OUT [--bound OUT --lookup L
// --subdivisions S]`
void add_tabulate_command(CLI::App& app);

}  // namespace cc::app
