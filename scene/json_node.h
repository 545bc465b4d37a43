// Reading the project's JSON input files (scenes, bench results) with a located error for
// every rejection.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec3.h"
#include "scene/limits.h"
#include "scene/scene_error.h"

namespace cc {

// The value as JSON text, nested at most 3 levels deep and cut to 80 characters, so quoting a
// pathological value in a message costs nothing.
std::string describe_json(const nlohmann::json& value);

// `key` as one RFC 6901 pointer token ('~' as "~0", '/' as "~1").
std::string escape_pointer_token(std::string_view key);

// "a, b, c".
std::string join_names(const std::vector<std::string>& items);

// The parsed document, or SceneError at the document root naming the line and column of a
// syntax error (or of a number out of range).
nlohmann::json parse_json_document(std::string_view text, const std::string& file);

// A JSON value with its pointer path: every accessor validates and throws SceneError naming the
// file, the pointer, the value and what was expected. `Context` is the reader's state for one
// file; it has the file's name as `file`, and every child node shares it.
template <typename Context>
class JsonNode {
  public:
    JsonNode(const nlohmann::json& value, std::string path, Context& ctx)
        : value_(value), path_(std::move(path)), ctx_(ctx) {}

    const std::string& path() const { return path_; }
    const nlohmann::json& raw() const { return value_; }

    [[noreturn]] void fail(const std::string& expected) const {
        throw SceneError(ctx_.file, path_,
                         "got " + describe_json(value_) + ", expected " + expected);
    }
    [[noreturn]] void fail_here(const std::string& message) const {
        throw SceneError(ctx_.file, path_, message);
    }

    const JsonNode& require_object() const {
        if (!value_.is_object()) fail("an object");
        return *this;
    }

    // An object whose keys must all be in `allowed`.
    const JsonNode& object(std::initializer_list<std::string_view> allowed) const {
        if (!value_.is_object()) fail("an object");
        for (const auto& [key, _] : value_.items()) {
            if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
                std::vector<std::string> names(allowed.begin(), allowed.end());
                throw SceneError(
                    ctx_.file, path_ + "/" + escape_pointer_token(key),
                    "unknown key \"" + key + "\", expected one of: " + join_names(names));
            }
        }
        return *this;
    }

    bool has(std::string_view key) const { return value_.contains(key); }

    JsonNode operator[](std::string_view key) const {
        const std::string sub = path_ + "/" + escape_pointer_token(key);
        auto it = value_.find(key);
        if (it == value_.end()) {
            throw SceneError(ctx_.file, sub, "missing required key \"" + std::string(key) + "\"");
        }
        return JsonNode(*it, sub, ctx_);
    }

    std::optional<JsonNode> optional(std::string_view key) const {
        if (!has(key)) return std::nullopt;
        return (*this)[key];
    }

    std::vector<JsonNode> array(std::size_t min_size = 0) const {
        if (!value_.is_array()) fail("an array");
        if (value_.size() < min_size) {
            fail("an array of at least " + std::to_string(min_size) + " element(s)");
        }
        std::vector<JsonNode> items;
        items.reserve(value_.size());
        for (std::size_t i = 0; i < value_.size(); ++i) {
            items.emplace_back(value_[i], path_ + "/" + std::to_string(i), ctx_);
        }
        return items;
    }

    double number() const {
        if (!value_.is_number()) fail("a number");
        const double v = value_.get<double>();
        if (!std::isfinite(v)) fail("a finite number");
        return v;
    }

    double number_in(double lo, double hi, const char* expected) const {
        const double v = number();
        if (!(v >= lo && v <= hi)) fail(expected);
        return v;
    }

    double positive() const {
        const double v = number();
        if (!(v > 0)) fail("a number > 0");
        return v;
    }

    double non_negative() const {
        const double v = number();
        if (!(v >= 0)) fail("a number >= 0");
        return v;
    }

    int integer(int lo, int hi) const {
        const std::string expected =
            "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        if (!value_.is_number_integer()) fail(expected);
        const auto v = value_.get<long long>();
        if (v < lo || v > hi) fail(expected);
        return static_cast<int>(v);
    }

    bool boolean() const {
        if (!value_.is_boolean()) fail("true or false");
        return value_.get<bool>();
    }

    std::string string() const {
        if (!value_.is_string()) fail("a string");
        return value_.get<std::string>();
    }

    std::string non_empty_string() const {
        std::string s = string();
        if (s.empty()) fail("a non-empty string");
        return s;
    }

    template <std::size_t N>
    std::array<double, N> numbers(const char* expected) const {
        if (!value_.is_array() || value_.size() != N) fail(expected);
        std::array<double, N> out{};
        for (std::size_t i = 0; i < N; ++i) {
            const nlohmann::json& e = value_[i];
            if (!e.is_number() || !std::isfinite(e.get<double>())) {
                JsonNode(e, path_ + "/" + std::to_string(i), ctx_).fail("a finite number");
            }
            out[i] = e.get<double>();
        }
        return out;
    }

    Vec3 vec3() const {
        const auto a = numbers<3>("an array of 3 finite numbers [x, y, z]");
        return {a[0], a[1], a[2]};
    }

    // A position in scene units, each coordinate within the engine's range (scene/limits.h).
    Vec3 point() const {
        const Vec3 p = vec3();
        const double c[3] = {p.x, p.y, p.z};
        for (std::size_t i = 0; i < 3; ++i) {
            if (!(std::abs(c[i]) <= kMaxAbsCoordinate)) {
                JsonNode(value_[i], path_ + "/" + std::to_string(i), ctx_)
                    .fail("a coordinate in [-1e6, 1e6] (the engine's range)");
            }
        }
        return p;
    }

    // A length in scene units: > 0 and within the engine's range (scene/limits.h).
    double length_value() const {
        const double v = number();
        if (!(v > 0 && v <= kMaxAbsCoordinate)) fail("a length in (0, 1e6]");
        return v;
    }

    // A coordinate in scene units: |value| within the engine's range (scene/limits.h).
    double coordinate() const {
        const double v = number();
        if (!(std::abs(v) <= kMaxAbsCoordinate)) fail("a coordinate in [-1e6, 1e6]");
        return v;
    }

    Vec3 direction() const {
        const Vec3 v = vec3();
        if (!(length(v) > 0) || !std::isfinite(length(v))) fail("a non-zero direction vector");
        return v;
    }

    // A colour, intensity or weight: each channel >= 0 and at most `hi`, by default the
    // radiometric limit (scene/limits.h).
    Rgb rgb(double hi = kMaxAbsRadiometric) const {
        const auto a = numbers<3>("an array of 3 finite numbers [r, g, b]");
        for (std::size_t i = 0; i < 3; ++i) {
            if (!(a[i] >= 0 && a[i] <= hi)) {
                JsonNode(value_[i], path_ + "/" + std::to_string(i), ctx_)
                    .fail(hi <= 1 ? "a number in [0, 1]" : "a number in [0, 1e6]");
            }
        }
        return {a[0], a[1], a[2]};
    }

    Rgb reflectance() const { return rgb(1.0); }

    Context& ctx() const { return ctx_; }

  private:
    const nlohmann::json& value_;
    std::string path_;
    Context& ctx_;
};

}  // namespace cc
