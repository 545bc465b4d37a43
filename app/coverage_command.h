#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck coverage [--source DIR] [--write | --check] [--ctest-dir BUILD]
// [--require-validated]`: the coverage matrix (harness/coverage/matrix.h) as docs/coverage.md
// and the per-section lines of docs/scene-format.md.
void add_coverage_command(CLI::App& app);

}  // namespace cc::app
