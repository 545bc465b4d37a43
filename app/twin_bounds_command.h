#pragma once

#include <CLI/CLI.hpp>

namespace cc::app {

// `crosscheck twin-bounds [--check] [--scenes-dir D] [--references R]`: the tabulation bounds of
// the measured twins (harness/compare/measured_twin.h), recorded with the references.
void add_twin_bounds_command(CLI::App& app);

}  // namespace cc::app
