#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck check SCENE [--renderer R] [--references DIR] [--diff OUT] [--image FILE |
// --renderer-command CMD [--timeout S]]`: render with the engine (or take the image under test
// from FILE or from another renderer run as CMD) and compare it with the committed reference of
// every renderer the scene declares (or R) under the scene's tolerance. Exit 0 pass or warn,
// 1 fail (or the renderer under test failed), 2 bad input.
void add_check_command(CLI::App& app);

}  // namespace cc::app
