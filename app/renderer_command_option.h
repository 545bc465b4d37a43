// The --renderer-command option's check, for `check` and `report`: a command template with
// {scene} and {out} (harness/references/command_renderer.h), and its --runs.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "app/exit_codes.h"
#include "harness/compare/statistical.h"
#include "harness/references/command_renderer.h"

namespace cc::app {

inline CLI::Validator renderer_command_template() {
    return CLI::Validator(
        [](const std::string& command) {
            try {
                validate_command_template(command);
            } catch (const std::invalid_argument& e) {
                return std::string(e.what());
            }
            return std::string();
        },
        "CMD {scene} {out}");
}

// --runs K: how many seeded runs a renderer under test makes against a statistical reference.
inline void add_runs_option(CLI::App& cmd, int& runs) {
    cmd.add_option("--runs", runs,
                   "With {seed} in --renderer-command: run it K times (seeds 1..K, default 8) "
                   "against a sampled reference's z-test; without {seed} it gives one image")
        ->check(CLI::Range(2, 64));
}

// The runs of `command` for `given` (0: not given): kEngineSeeds with {seed}, else 1; --runs
// without {seed} is bad input (the runs would all be the same image).
inline int seeded_runs(const std::string& command, int given) {
    const CommandRenderer r{command};
    if (!r.seeded()) {
        if (given != 0) {
            throw BadInput("--runs " + std::to_string(given) + ": the --renderer-command has no " +
                           "{seed}, so its runs would not be independent; add {seed} where the " +
                           "renderer takes its seed, or leave --runs out for one image");
        }
        return 1;
    }
    return given != 0 ? given : kEngineSeeds;
}

}  // namespace cc::app
