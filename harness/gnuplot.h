#pragma once

#include <filesystem>
#include <string>

namespace cc {

// True when gnuplot is on PATH (the charts need it; tools/install-deps.sh installs it).
bool gnuplot_available();

// Runs `dir`/plot.gp with gnuplot in `dir` (the script writes chart.svg there) and returns the
// SVG element, ready to inline in HTML; on failure, an HTML paragraph saying why.
std::string run_gnuplot_svg(const std::filesystem::path& dir);

}  // namespace cc
