#include "harness/coverage/coverage_doc.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <vector>

namespace cc {
// Named, not anonymous: a unity build may join this file with others of the same helpers.
namespace coverage_doc {

constexpr std::string_view kBegin = "<!-- coverage -->";
constexpr std::string_view kEnd = "<!-- /coverage -->";
constexpr std::size_t kScenesShown = 3;

std::string renderer_title(const std::string& name) {
    if (name == "povray") return "POV-Ray 3.7";
    if (name == "blender") return "Cycles (Blender 3.4)";
    return name;
}

// GitHub's anchor of a heading: lower case, letters, digits, '-' and '_' kept, spaces to '-'.
std::string anchor_of(std::string_view heading) {
    std::string a;
    for (unsigned char c : heading) {
        if (std::isalnum(c)) a += static_cast<char>(std::tolower(c));
        if (c == ' ') a += '-';
        if (c == '-' || c == '_') a += static_cast<char>(c);
    }
    return a;
}

struct Heading {
    std::string text;  // without the '#'s
    std::string anchor;
};

// Each heading of a markdown text by anchor, in document order.
std::vector<Heading> headings(std::string_view text) {
    std::vector<Heading> out;
    std::istringstream in{std::string(text)};
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("##", 0) != 0) continue;
        const std::string t = line.substr(line.find_first_not_of('#') + 1);
        out.push_back({t, anchor_of(t)});
    }
    return out;
}

std::string cell_text(std::string s) {
    std::string out;
    for (char c : s) {
        if (c == '|')
            out += "\\|";
        else if (c == '\n')
            out += ' ';
        else
            out += c;
    }
    return out;
}

std::string scenes_cell(const std::vector<ReferenceScene>& scenes) {
    std::string out;
    for (std::size_t i = 0; i < scenes.size() && i < kScenesShown; ++i) {
        if (i) out += ", ";
        out += "`" + scenes[i].scene + "`";
        if (!scenes[i].mark.empty()) out += " (" + scenes[i].mark + ")";
        if (scenes[i].statistical) out += " (z)";
    }
    if (scenes.size() > kScenesShown) {
        out += " and " + std::to_string(scenes.size() - kScenesShown) + " more";
    }
    return out;
}

std::string renderer_cell(const CoverageRow& row, const std::string& renderer) {
    if (!row.accepted()) return "";
    const auto r = row.references.find(renderer);
    if (r != row.references.end() && !r->second.empty()) return scenes_cell(r->second);
    const auto refusal = row.exporter_refusals.find(renderer);
    if (refusal != row.exporter_refusals.end()) return "refuses: " + cell_text(refusal->second);
    return "exports it; no reference scene";
}

std::string claims_cell(const CoverageRow& row) {
    std::string out;
    for (const Claim& c : row.claims) {
        if (!out.empty()) out += "; ";
        out += "`" + c.test + "` (" + c.kind + ")";
    }
    return out;
}

std::string verdict_cell(const CoverageRow& row) {
    const std::string v = row.verdict();
    if (v == "nothing") return "**nothing**";
    if (v == "refused by the loader")
        return "refused by the loader: " + cell_text(row.loader_refusal);
    return v;
}

void table_head(std::ostringstream& out, const CoverageMatrix& m, const char* first,
                bool with_why) {
    out << "| " << first << " |" << (with_why ? " what they share |" : "");
    for (const std::string& r : m.renderers) out << " " << renderer_title(r) << " |";
    out << " exact relations, closed forms | validated by |\n|---|" << (with_why ? "---|" : "");
    for (std::size_t i = 0; i < m.renderers.size(); ++i) out << "---|";
    out << "---|---|\n";
}

void table_row(std::ostringstream& out, const CoverageMatrix& m, const CoverageRow& row,
               bool with_why) {
    out << "| " << row.title << " `" << row.id << "` |";
    if (with_why) out << " " << row.why << " |";
    for (const std::string& r : m.renderers) out << " " << renderer_cell(row, r) << " |";
    out << " " << claims_cell(row) << " | " << verdict_cell(row) << " |\n";
}

std::size_t count(const std::vector<CoverageRow>& rows, const std::string& verdict) {
    return static_cast<std::size_t>(std::count_if(
        rows.begin(), rows.end(), [&](const CoverageRow& r) { return r.verdict() == verdict; }));
}

// The features of each section, in the order of the sections in docs/scene-format.md.
std::vector<std::pair<Heading, std::vector<const CoverageRow*>>> sections(
    const CoverageMatrix& m, std::string_view scene_format) {
    std::vector<std::pair<Heading, std::vector<const CoverageRow*>>> out;
    for (const Heading& h : headings(scene_format)) {
        std::vector<const CoverageRow*> rows;
        for (const CoverageRow& r : m.features) {
            if (r.section == h.anchor) rows.push_back(&r);
        }
        if (!rows.empty()) out.emplace_back(h, rows);
    }
    return out;
}

// One line of a section's block: the feature and the renderers that reference it.
std::string block_line(const CoverageMatrix& m, const CoverageRow& row) {
    std::vector<std::string> by;
    for (const std::string& r : m.renderers) {
        const auto it = row.references.find(r);
        if (it == row.references.end() || it->second.empty()) continue;
        const bool all_statistical =
            std::all_of(it->second.begin(), it->second.end(),
                        [](const ReferenceScene& s) { return s.statistical; });
        by.push_back(renderer_title(r) + (all_statistical ? " (statistical)" : ""));
    }
    std::string line = "> - " + row.title + " (`" + row.id + "`): ";
    if (!by.empty()) {
        for (std::size_t i = 0; i < by.size(); ++i) line += (i ? ", " : "") + by[i];
    } else {
        const std::string v = row.verdict();
        line += v == "nothing" ? "no reference renderer, and nothing else validates it"
                               : "no reference renderer; validated by " + v;
    }
    return line;
}

}  // namespace coverage_doc

using namespace coverage_doc;

std::string coverage_markdown(const CoverageMatrix& m, std::string_view scene_format) {
    std::ostringstream out;
    out << "# Coverage: what validates each feature of the scene format\n\n"
           "Generated by `crosscheck coverage --write` from the suite; do not edit. The CTest "
           "`coverage.matches-docs` fails when this page differs from what the command writes, "
           "and `coverage.nothing-unvalidated` when a feature or pair the loader accepts is "
           "validated by nothing.\n\n"
           "Each row is a feature of [the scene format](scene-format.md), or a pair of features "
           "whose code paths meet (`scene/scene_features.h` lists them, with stable ids). Whether "
           "the loader accepts it, and what each exporter refuses, comes from a probe scene: the "
           "smallest scene using it, loaded and exported (`harness/coverage/probe.h`). A "
           "renderer's column names the reference scenes that use it (tests "
           "`<renderer>.<scene>`, per pixel, or by the z-test where marked (z)), from the scene "
           "folders of `tests/coverage/registry.json`; where there is none, the exporter's "
           "refusal of the probe. The relations column names the tests the registry's claims "
           "list: an exact relation (two computations equal to the bit, or within a computed "
           "bound) or a closed form (an image equal to a formula).\n\n";
    out << "| scene folder | tests | reference | marked |\n|---|---|---|---|\n";
    for (const SceneSuite& s : m.registry.suites) {
        out << "| `" << s.folder.string() << "/` | `" << s.test << "` | " << cell_text(s.how)
            << " | " << (s.mark.empty() ? "" : "(" + s.mark + ")") << " |\n";
    }
    out << "| a scene's `meta.measured_twin` | `tests/coverage/registry.json`'s "
           "`measured_twin_tests` | the twin, through its analytic scene's reference and the "
           "tabulation bound | (measured twin) |\n";
    out << "\n| | features | interacting pairs |\n|---|---|---|\n";
    for (const char* v :
         {"reference", "exact relation", "closed form", "nothing", "refused by the loader"}) {
        out << "| " << v << " | " << count(m.features, v) << " | " << count(m.pairs, v) << " |\n";
    }
    out << "\n## Features\n\n";
    for (const auto& [heading, rows] : sections(m, scene_format)) {
        out << "### " << heading.text << "\n\n[scene-format.md](scene-format.md#" << heading.anchor
            << ")\n\n";
        table_head(out, m, "feature", false);
        for (const CoverageRow* r : rows) table_row(out, m, *r, false);
        out << "\n";
    }
    out << "## Interacting pairs\n\n";
    table_head(out, m, "pair", true);
    for (const CoverageRow& r : m.pairs) table_row(out, m, r, true);
    out << "\n## Claims\n\nThe tests of `tests/coverage/registry.json` that validate without a "
           "reference scene.\n\n| test | kind | what it holds | validates |\n|---|---|---|---|\n";
    for (const Claim& c : m.registry.claims) {
        out << "| `" << c.test << "` | " << c.kind << " | " << cell_text(c.what) << " | ";
        for (std::size_t i = 0; i < c.validates.size(); ++i) {
            out << (i ? ", " : "") << "`" << c.validates[i] << "`";
        }
        out << " |\n";
    }
    if (!m.problems.empty()) {
        out << "\n## Problems\n\n";
        for (const std::string& p : m.problems) out << "- " << p << "\n";
    }
    return out.str();
}

std::string annotate_scene_format(std::string_view scene_format, const CoverageMatrix& m) {
    std::map<std::string, std::vector<const CoverageRow*>> by_anchor;
    for (const auto& [heading, rows] : sections(m, scene_format)) by_anchor[heading.anchor] = rows;
    std::vector<std::string> lines;
    std::istringstream in{std::string(scene_format)};
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    std::string out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        out += lines[i] + "\n";
        if (lines[i].rfind("##", 0) != 0) continue;
        const std::string text = lines[i].substr(lines[i].find_first_not_of('#') + 1);
        const auto it = by_anchor.find(anchor_of(text));
        if (it == by_anchor.end()) continue;
        // Skip a block written before: a blank line, the markers and what is between them.
        if (i + 2 < lines.size() && lines[i + 1].empty() && lines[i + 2] == kBegin) {
            std::size_t j = i + 2;
            while (j < lines.size() && lines[j] != kEnd) ++j;
            i = j;
        }
        out += "\n" + std::string(kBegin) + "\n> Referenced by ([coverage matrix](coverage.md#" +
               it->first + ")):\n";
        for (const CoverageRow* r : it->second) out += block_line(m, *r) + "\n";
        out += std::string(kEnd) + "\n";
    }
    return out;
}

}  // namespace cc
