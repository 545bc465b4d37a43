#pragma once

#include <stdexcept>

namespace cc::app {

inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

// Bad input that is not a scene (an image, a reference, an argument's value): exit 2.
struct BadInput : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A command that decided its own exit code (compare, refs --check, report).
struct ExitWith {
    int code;
};

}  // namespace cc::app
