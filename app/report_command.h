#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck report [--out DIR] [--junit FILE] [--scenes GLOB] [--renderers LIST]
// [--shard i/n] [--merge DIR...]`: renders the canonical suite, compares with every available
// reference, writes DIR/index.html, DIR/results.json and JUnit XML. Exit 1 if any comparison
// fails.
void add_report_command(CLI::App& app);

}  // namespace cc::app
