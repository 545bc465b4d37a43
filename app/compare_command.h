#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck compare A B [--fail T] [--fail-percent P] [--hard-fail H] [--warn T]
// [--warn-percent P] [--hard-warn H] [--allow-failures N] [--diff OUT]`, with idiff's exit
// codes: 0 pass, 1 warn, 2 fail, 3 size mismatch, 4 file error.
void add_compare_command(CLI::App& app);

}  // namespace cc::app
