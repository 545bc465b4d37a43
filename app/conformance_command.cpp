#include "app/conformance_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/exit_codes.h"
#include "core/atomic_file.h"
#include "core/sha256.h"
#include "harness/report/conformance.h"
#include "harness/report/writer.h"

namespace cc::app {
namespace {

struct ConformanceArgs {
    std::vector<std::string> results;
    std::string output;
    std::string check;
};

ConformanceRun read_run(const std::string& spec) {
    const std::size_t eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size()) {
        throw BadInput("conformance: --results " + spec + ": expected NAME=RESULTS.json");
    }
    ConformanceRun run{spec.substr(0, eq), spec.substr(eq + 1), {}};
    // A renderer whose run is absent is an error: the table would silently lose its column.
    if (!std::filesystem::is_regular_file(run.results)) {
        throw BadInput("conformance: " + run.renderer + ": no results at " + run.results +
                       " (its report run has not written them)");
    }
    run.entries = read_results_json(run.results);
    return run;
}

// The first line where the two texts differ, 1-based, both lines quoted.
std::string first_differing_line(const std::string& a, const std::string& b) {
    std::size_t line = 1, i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i]) {
        if (a[i] == '\n') ++line;
        ++i;
    }
    const auto line_at = [](const std::string& s, std::size_t at) {
        const std::size_t begin = s.rfind('\n', at == 0 ? 0 : at - 1);
        const std::size_t from = begin == std::string::npos || at == 0 ? 0 : begin + 1;
        return s.substr(from, s.find('\n', from) - from);
    };
    return "line " + std::to_string(line) + ": committed \"" + line_at(a, i) +
           "\", the runs give \"" + line_at(b, i) + "\"";
}

void run_conformance(const ConformanceArgs& args) {
    if (args.output.empty() == args.check.empty()) {
        throw BadInput("conformance: give exactly one of -o (write the table) and --check");
    }
    std::vector<ConformanceRun> runs;
    std::string command = "crosscheck conformance";
    for (const std::string& spec : args.results) {
        runs.push_back(read_run(spec));
        command += " --results " + runs.back().renderer + "=RUN/results.json";
    }
    command += " -o docs/conformance.md";
    const std::string table = conformance_markdown(runs, command);
    if (!args.output.empty()) {
        write_text_file(args.output, table);
        std::printf("conformance: %zu renderers -> %s\n", runs.size(), args.output.c_str());
        return;
    }
    const std::string committed =
        std::filesystem::is_regular_file(args.check) ? read_file_bytes(args.check) : "";
    if (committed != table) {
        std::fprintf(stderr,
                     "conformance: %s is not the table the runs give (%s); regenerate it with "
                     "%s\n",
                     args.check.c_str(), first_differing_line(committed, table).c_str(),
                     command.c_str());
        throw ExitWith{kExitFailure};
    }
    std::printf("conformance: %s matches the runs of %zu renderers\n", args.check.c_str(),
                runs.size());
}

}  // namespace

void add_conformance_command(CLI::App& app) {
    auto args = std::make_shared<ConformanceArgs>();
    CLI::App* cmd = app.add_subcommand(
        "conformance",
        "Write (or check) the conformance table of renderers under test from their report runs: "
        "per feature, agrees, differs (with the cause and the factor) or not supported");
    cmd->add_option("--results", args->results,
                    "NAME=RESULTS.json: a renderer's `report --renderer-command` run, one column")
        ->required();
    cmd->add_option("-o,--output", args->output, "Write the table (Markdown)");
    cmd->add_option("--check", args->check,
                    "Fail (exit 1) unless this file is the table the runs give");
    cmd->callback([args] { run_conformance(*args); });
}

}  // namespace cc::app
