// Strict reading of a JSON document with messages that name the file and the key path
// ("scenes/a.json: objects[3].color: expected a colour '#RRGGBB', got 12").
//
// Implements: typed getters that reject wrong types, non-finite numbers and out-of-range
// values; unknown-key detection; line and column for syntax errors.
// Does not implement: JSON Schema validation (docs/scene.schema.json documents the format;
// this reader is what enforces it).
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

class JsonReader {
public:
    JsonReader(const nlohmann::json& value, std::string file, std::string path)
        : value_(value), file_(std::move(file)), path_(std::move(path)) {}

    // Parses `text`; a syntax error throws InputError with "line L, column C".
    static nlohmann::json parseDocument(const std::string& text, const std::string& file);

    const nlohmann::json& value() const { return value_; }
    const std::string& path() const { return path_; }
    const std::string& file() const { return file_; }

    bool has(std::string_view key) const;
    JsonReader child(std::string_view key) const;  // the key must exist
    JsonReader element(std::size_t index) const;
    std::size_t arraySize() const;                 // throws unless an array

    void requireObject() const;
    // Throws on any key not in `known`.
    void rejectUnknownKeys(std::initializer_list<std::string_view> known) const;

    double number() const;
    double numberInRange(double lo, double hi, bool loInclusive, bool hiInclusive) const;
    int integerInRange(int lo, int hi) const;
    bool boolean() const;
    std::string string() const;
    Vec3d vec3() const;
    Vec4f colorSrgb() const;  // "#RRGGBB" or "#RRGGBBAA", encoded values
    std::vector<double> numbers() const;  // an array of finite numbers

    // Throws an InputError for this place.
    [[noreturn]] void fail(const std::string& problem) const;

private:
    static std::string describe(const nlohmann::json& v);
    const nlohmann::json& value_;
    std::string file_;
    std::string path_;
};

}  // namespace rasterpipe
