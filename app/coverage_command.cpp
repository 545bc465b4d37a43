#include "app/coverage_command.h"

#include <cstdio>
#include <memory>
#include <sstream>

#include "app/exit_codes.h"
#include "core/atomic_file.h"
#include "core/sha256.h"
#include "harness/coverage/coverage_doc.h"
#include "harness/coverage/matrix.h"

namespace cc::app {
namespace {

struct CoverageArgs {
    std::string source = ".";
    bool write = false;
    bool check = false;
    std::string ctest_dir;
    bool require_validated = false;
};

// The first line where two texts differ, 1-based; 0 when they are equal.
std::size_t first_difference(const std::string& a, const std::string& b) {
    std::istringstream x(a), y(b);
    std::string l, r;
    for (std::size_t n = 1;; ++n) {
        const bool more_a = static_cast<bool>(std::getline(x, l));
        const bool more_b = static_cast<bool>(std::getline(y, r));
        if (!more_a && !more_b) return 0;
        if (more_a != more_b || l != r) return n;
    }
}

void run_coverage(const CoverageArgs& args) {
    if (args.write && args.check) throw BadInput("coverage: --write and --check are exclusive");
    CoverageInputs inputs{args.source, std::nullopt};
    if (!args.ctest_dir.empty()) inputs.ctest_names = ctest_names(args.ctest_dir);
    const CoverageMatrix m = build_coverage_matrix(inputs);

    const std::filesystem::path docs = std::filesystem::path(args.source) / "docs";
    const std::string format = read_file_bytes(docs / "scene-format.md");
    const std::string coverage = coverage_markdown(m, format);
    const std::string annotated = annotate_scene_format(format, m);
    int status = 0;
    if (args.write) {
        write_text_file(docs / "coverage.md", coverage);
        write_text_file(docs / "scene-format.md", annotated);
        std::printf("coverage: wrote %s and %s\n", (docs / "coverage.md").c_str(),
                    (docs / "scene-format.md").c_str());
    } else if (args.check) {
        std::string committed;
        try {
            committed = read_file_bytes(docs / "coverage.md");
        } catch (const std::exception&) {
        }
        for (const auto& [name, want, have] : {std::tuple{"coverage.md", coverage, committed},
                                               std::tuple{"scene-format.md", annotated, format}}) {
            if (const std::size_t line = first_difference(want, have)) {
                std::printf(
                    "coverage: docs/%s differs from what the suite gives at line %zu; "
                    "`crosscheck coverage --write` regenerates it\n",
                    name, line);
                status = 1;
            }
        }
        if (status == 0) std::printf("coverage: docs/coverage.md and docs/scene-format.md agree\n");
    } else if (!args.require_validated) {
        std::fputs(coverage.c_str(), stdout);
    }
    if (args.require_validated) {
        for (const std::string& p : m.problems) std::printf("coverage: problem: %s\n", p.c_str());
        const auto unvalidated = m.unvalidated();
        for (const CoverageRow* r : unvalidated) {
            std::printf("coverage: validated by nothing: %s (%s)\n", r->id.c_str(),
                        r->title.c_str());
        }
        if (!m.problems.empty() || !unvalidated.empty()) status = 1;
        if (status == 0) {
            std::printf("coverage: every feature and pair the loader accepts is validated\n");
        }
    }
    if (status != 0) throw ExitWith{status};
}

}  // namespace

void add_coverage_command(CLI::App& app) {
    auto args = std::make_shared<CoverageArgs>();
    CLI::App* cmd = app.add_subcommand(
        "coverage",
        "The coverage matrix: each feature of the scene format and each interacting pair, with "
        "what validates it (reference scenes per renderer, exact relations, closed forms, or "
        "nothing); printed, or written to docs/coverage.md and docs/scene-format.md");
    cmd->add_option("--source", args->source,
                    "The repository (scenes/, references/, tests/, docs/)");
    cmd->add_flag("--write", args->write,
                  "Write docs/coverage.md and the generated lines of docs/scene-format.md");
    cmd->add_flag("--check", args->check,
                  "Exit 1 when docs/coverage.md or docs/scene-format.md differs from what the "
                  "suite gives");
    cmd->add_option("--ctest-dir", args->ctest_dir,
                    "A build folder: hold the registry's test names to its `ctest -N`");
    cmd->add_flag("--require-validated", args->require_validated,
                  "Exit 1 when something the loader accepts is validated by nothing, or the "
                  "registry names a test that does not exist");
    cmd->callback([args] { run_coverage(*args); });
}

}  // namespace cc::app
