#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck conformance --results NAME=RESULTS.json… (-o TABLE.md | --check TABLE.md)`: the
// conformance table of renderers under test from their report runs (docs/conformance.md).
void add_conformance_command(CLI::App& app);

}  // namespace cc::app
