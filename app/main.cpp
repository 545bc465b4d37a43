// crosscheck: render scenes with the engine, export them to reference renderers, compare.
// Exit codes: 0 success; 2 bad input (scene, arguments, images), with a message on stderr;
// 1 any other failure. `compare` has idiff's codes (see compare_command.h).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "app/bench_command.h"
#include "app/check_command.h"
#include "app/compare_command.h"
#include "app/conformance_command.h"
#include "app/coverage_command.h"
#include "app/exit_codes.h"
#include "app/export_command.h"
#include "app/refs_command.h"
#include "app/render_command.h"
#include "app/report_command.h"
#include "app/tabulate_command.h"
#include "app/twin_bounds_command.h"
#include "scene/scene_loader.h"

int main(int argc, char** argv) {
    CLI::App app{"crosscheck: cross-validation of local-illumination rendering", "crosscheck"};
    app.require_subcommand(1);
    app.set_version_flag("--version", CROSSCHECK_VERSION);
    cc::app::add_render_command(app);
    cc::app::add_export_command(app);
    cc::app::add_refs_command(app);
    cc::app::add_compare_command(app);
    cc::app::add_check_command(app);
    cc::app::add_report_command(app);
    cc::app::add_bench_command(app);
    cc::app::add_tabulate_command(app);
    cc::app::add_twin_bounds_command(app);
    cc::app::add_coverage_command(app);
    cc::app::add_conformance_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return cc::app::kExitBadInput;
    } catch (const cc::app::ExitWith& e) {
        return e.code;
    } catch (const cc::SceneError& e) {
        std::fprintf(stderr, "crosscheck: error: %s\n", e.what());
        return cc::app::kExitBadInput;
    } catch (const cc::app::BadInput& e) {
        std::fprintf(stderr, "crosscheck: error: %s\n", e.what());
        return cc::app::kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "crosscheck: error: %s\n", e.what());
        return cc::app::kExitFailure;
    }
    return 0;
}
