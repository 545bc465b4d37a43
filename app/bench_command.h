#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck bench [--out DIR] [--scenes GLOB] [--runs N] [--perf] [--no-povray]`
void add_bench_command(CLI::App& app);

}  // namespace cc::app
