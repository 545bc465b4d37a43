#include "harness/common/gnuplot.h"

#include <chrono>

#include "core/sha256.h"
#include "harness/common/html.h"
#include "harness/process/subprocess.h"

namespace cc {

bool gnuplot_available() {
    return find_executable("gnuplot").has_value();
}

std::string gnuplot_quoted(const std::string& text) {
    std::string q = "'";
    for (const char c : text) {
        if (c == '\'') {
            q += "''";
        } else {
            q += static_cast<unsigned char>(c) < 0x20 ? ' ' : c;
        }
    }
    return q + "'";
}

std::string run_gnuplot_svg(const std::filesystem::path& dir) {
    ProcessSpec spec;
    spec.argv = {"gnuplot", "plot.gp"};
    spec.working_directory = dir;
    spec.timeout = std::chrono::seconds(30);
    const ProcessResult r = run_process(spec);
    if (!r.ok()) return "<p>gnuplot failed: " + html_escape(r.describe()) + "</p>";
    const std::string svg = read_file_bytes(dir / "chart.svg");
    const auto start = svg.find("<svg");
    return start == std::string::npos ? svg : svg.substr(start);
}

}  // namespace cc
