// The conformance table (docs/conformance.md): per renderer under test and per feature of the
// scene format, what its run over the suite (`crosscheck report --renderer-command`, the rows of
// its results.json) showed: agrees within tolerance, differs (with the cause attribution named
// and the measured factor), or not supported (with the reason the renderer gave).
#pragma once

#include <string>
#include <vector>

#include "harness/report/entry.h"

namespace cc {

struct ConformanceRun {
    std::string renderer;              // the column's name: "sunflow"
    std::string results;               // the results.json it was read from, as given
    std::vector<ReportEntry> entries;  // its rows
};

// The table as Markdown. Each row's scene is loaded from its scene_file (relative to the
// current folder) for the features it uses (scene/scene_features.h); `command` is the command
// line that made the table, written into it.
std::string conformance_markdown(const std::vector<ConformanceRun>& runs,
                                 const std::string& command);

}  // namespace cc
