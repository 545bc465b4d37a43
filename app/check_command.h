#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck check SCENE [--renderer povray] [--references DIR] [--diff OUT]`: render with the
// engine and compare with the committed reference under the scene's tolerance. Exit 0 pass or
// warn, 1 fail.
void add_check_command(CLI::App& app);

}  // namespace cc::app
