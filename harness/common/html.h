// Text made safe inside HTML elements and attribute values (the report, the bench page, a
// chart that failed to draw).
#pragma once

#include <string>

namespace cc {

std::string html_escape(const std::string& text);

// One number as the printf format `format` (one double conversion) writes it: a page's figures.
std::string format_number(const char* format, double v);

}  // namespace cc
