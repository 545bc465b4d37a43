#include "scene/json_node.h"

namespace cc {

using json = nlohmann::json;

namespace {

std::string shallow_dump(const json& value, int depth) {
    if (!value.is_structured()) return value.dump();
    if (depth == 0 || value.empty()) return value.is_array() ? "[...]" : "{...}";
    std::string out = value.is_array() ? "[" : "{";
    for (auto it = value.begin(); it != value.end() && out.size() < 80; ++it) {
        if (out.size() > 1) out += ", ";
        if (value.is_object()) out += json(it.key()).dump() + ": ";
        out += shallow_dump(*it, depth - 1);
    }
    return out + (value.is_array() ? "]" : "}");
}

}  // namespace

std::string describe_json(const json& value) {
    std::string text = shallow_dump(value, 3);
    if (text.size() > 80) text = text.substr(0, 77) + "...";
    return text;
}

std::string escape_pointer_token(std::string_view key) {
    std::string out;
    for (char c : key) {
        if (c == '~') {
            out += "~0";
        } else if (c == '/') {
            out += "~1";
        } else {
            out += c;
        }
    }
    return out;
}

std::string join_names(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
    return out;
}

namespace {

// "line L, column C" of the 1-based byte offset nlohmann reports.
std::string line_and_column(std::string_view text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// The part of nlohmann's message from `marker` on (dropping its "[json.exception...]" prefix).
std::string after(const std::string& what, const std::string& marker) {
    const auto at = what.find(marker);
    if (at == std::string::npos) return what;
    return what.substr(marker == "] " ? at + 2 : at);
}

}  // namespace

json parse_json_document(std::string_view text, const std::string& file) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        throw SceneError(file, "",
                         "malformed JSON at " + line_and_column(text, e.byte) + ": " +
                             after(e.what(), "syntax error"));
    } catch (const json::exception& e) {
        // e.g. out_of_range 406, a number that overflows a double: locate the offending token.
        const std::string what = e.what();
        const auto q1 = what.find('\''), q2 = what.rfind('\'');
        std::string where;
        if (q1 != std::string::npos && q2 > q1) {
            const auto at = text.find(what.substr(q1 + 1, q2 - q1 - 1));
            if (at != std::string_view::npos) where = " at " + line_and_column(text, at + 1);
        }
        throw SceneError(file, "", "malformed JSON" + where + ": " + after(what, "] "));
    }
}

}  // namespace cc
