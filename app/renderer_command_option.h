// The --renderer-command option's check, for `check` and `report`: a command template with
// {scene} and {out} (harness/references/command_renderer.h).
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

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

}  // namespace cc::app
