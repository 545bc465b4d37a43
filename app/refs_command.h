#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck refs [--renderer R]... [SCENE...] [--check] [--force] [--jobs N] [--povray PATH]
// [--blender PATH] [--timeout S] [--references DIR]`: regenerate the references of every
// renderer each scene declares in meta.references (skipping those whose inputs are unchanged),
// or with --check re-render into a temporary folder and compare with the committed references
// (drift).
void add_refs_command(CLI::App& app);

}  // namespace cc::app
