// Text for the HTML pages (the report, the bench page, a chart that failed to draw): made safe
// inside elements and attribute values, and numbers as a printf format writes them.
#pragma once

#include <string>

namespace cc {

std::string html_escape(const std::string& text);

// One number as the printf format `format` (one double conversion) writes it: a page's figures.
std::string format_number(const char* format, double v);

}  // namespace cc
