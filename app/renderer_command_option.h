// The --renderer-command option's check, for `check` and `report`: a command template with
// {scene} and {out} (harness/references/command_renderer.h), and its --runs.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "app/exit_codes.h"
#include "harness/compare/held_tolerance.h"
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
                   "With {seed} in --renderer-command: run it K times (seeds 1..K, default " +
                       std::to_string(kEngineSeeds) +
                       ") against a sampled reference's z-test; without {seed} it gives one image")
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

// --tolerance-scale F and --tolerance-reason TEXT: a looser tolerance for a renderer under test
// (harness/compare/held_tolerance.h).
inline void add_tolerance_options(CLI::App& cmd, HeldTolerance& held) {
    cmd.add_option("--tolerance-scale", held.scale,
                   "Hold the renderer under test to F x each scene's fail_steps and hard_fail "
                   "(F >= 1, default 1: the scene's tolerance), said in every row; needs "
                   "--tolerance-reason");
    cmd.add_option("--tolerance-reason", held.reason,
                   "Why the renderer under test is held to the looser tolerance (e.g. float32 "
                   "arithmetic in its shaders)");
}

// The held tolerance, checked (bad input otherwise).
inline HeldTolerance held_tolerance(const HeldTolerance& held) {
    try {
        validate_held_tolerance(held);
    } catch (const std::invalid_argument& e) {
        throw BadInput(e.what());
    }
    return held;
}

}  // namespace cc::app
