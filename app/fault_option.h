// --inject-fault, for `report` and `render`: a testing aid that breaks the engine on purpose
// (engine/integrator.h's FaultInjection), to see the comparison and the attribution catch it.
#pragma once

#include <regex>
#include <string>

#include "app/exit_codes.h"
#include "engine/integrator.h"

namespace cc::app {

// "unclamped-n-dot-l" or "scale:TERM:LIGHT:FACTOR" with TERM diffuse|highlight, LIGHT a light's
// name, "environment" for the scene's environment (Environment::kLightName), or * for every light
// and the environment.
inline FaultInjection parse_fault(const std::string& spec) {
    FaultInjection f;
    if (spec.empty()) return f;
    if (spec == "unclamped-n-dot-l") {
        f.kind = FaultInjection::Kind::kUnclampedNdotL;
        return f;
    }
    static const std::regex scale(R"(scale:(diffuse|highlight):([^:]+):([0-9.eE+-]+))");
    std::smatch m;
    if (!std::regex_match(spec, m, scale)) {
        throw BadInput("--inject-fault " + spec +
                       ": expected unclamped-n-dot-l or scale:TERM:LIGHT:FACTOR");
    }
    f.kind = FaultInjection::Kind::kScaleTerm;
    f.term = m[1] == "diffuse" ? kTermDiffuse : kTermGlossy;
    f.light = m[2] == "*" ? "" : std::string(m[2]);
    f.factor = std::stod(m[3]);
    return f;
}

}  // namespace cc::app
