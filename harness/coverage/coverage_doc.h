// The coverage matrix as documents: docs/coverage.md, written whole, and the lines of
// docs/scene-format.md that say at each section which renderers reference its keys, written
// between markers so that the rest of the page stays as it is written by hand.
#pragma once

#include <string>
#include <string_view>

#include "harness/coverage/matrix.h"

namespace cc {

// docs/coverage.md. `scene_format` is docs/scene-format.md's text, whose headings title the
// matrix's sections (the same words, so the same anchors).
std::string coverage_markdown(const CoverageMatrix& matrix, std::string_view scene_format);

// docs/scene-format.md with, under each heading that is a feature's section, one generated
// block between "<!-- coverage -->" and "<!-- /coverage -->" (replaced when present): each of
// the section's features with the renderers whose reference scenes use it, and a link to its
// rows of the matrix.
std::string annotate_scene_format(std::string_view scene_format, const CoverageMatrix& matrix);

}  // namespace cc
