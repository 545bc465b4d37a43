#pragma once

#include <filesystem>
#include <string>

namespace cc {

// True when gnuplot is on PATH (the charts need it; tools/install-deps.sh installs it).
bool gnuplot_available();

// `text` as a gnuplot single-quoted string: a quote inside is written twice, and control
// characters (a newline would end the string's command) become spaces.
std::string gnuplot_quoted(const std::string& text);

// Runs `dir`/plot.gp with gnuplot in `dir` (the script writes chart.svg there) and returns the
// SVG element, ready to inline in HTML; on failure, an HTML paragraph saying why.
std::string run_gnuplot_svg(const std::filesystem::path& dir);

}  // namespace cc
