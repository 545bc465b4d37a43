#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck refs [--renderer povray] [SCENE...] [--check] [--force] [--povray PATH]
// [--timeout S] [--references DIR]`: regenerate references (skipping scenes whose inputs are
// unchanged), or with --check re-render into a temporary folder and compare with the committed
// reference (drift).
void add_refs_command(CLI::App& app);

}  // namespace cc::app
