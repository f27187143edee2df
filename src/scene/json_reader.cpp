#include <rasterpipe/scene/json_reader.hpp>

#include <cmath>
#include <cstdio>

#include <rasterpipe/image/color.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

nlohmann::json JsonReader::parseDocument(const std::string& text, const std::string& file) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& error) {
        // error.byte is 1-based and points just past the offending character.
        std::size_t offset = error.byte > 0 ? error.byte - 1 : 0;
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        std::string what = error.what();
        // nlohmann prefixes "[json.exception.parse_error.101] parse error at line 1, column 2: ".
        auto colon = what.find(": ");
        std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
        throw InputError(file, "line " + std::to_string(line) + ", column " + std::to_string(column),
                         "invalid JSON: " + detail);
    } catch (const nlohmann::json::exception& error) {
        // Not a syntax error but a value JSON cannot hold here, e.g. a number overflow
        // (1e999); nlohmann gives no position for these.
        std::string what = error.what();
        auto bracket = what.find("] ");
        throw InputError(file, "", "invalid JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
    }
}

std::string JsonReader::describe(const nlohmann::json& v) {
    std::string text = v.dump();
    if (text.size() > 40) text = text.substr(0, 37) + "...";
    return text;
}

void JsonReader::fail(const std::string& problem) const { throw InputError(file_, path_, problem); }

bool JsonReader::has(std::string_view key) const {
    return value_.is_object() && value_.contains(std::string(key));
}

JsonReader JsonReader::child(std::string_view key) const {
    requireObject();
    auto it = value_.find(std::string(key));
    std::string childPath = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
    if (it == value_.end()) throw InputError(file_, childPath, "is required");
    return JsonReader(*it, file_, childPath);
}

JsonReader JsonReader::element(std::size_t index) const {
    return JsonReader(value_.at(index), file_, path_ + "[" + std::to_string(index) + "]");
}

std::size_t JsonReader::arraySize() const {
    if (!value_.is_array()) fail("expected an array, got " + describe(value_));
    return value_.size();
}

void JsonReader::requireObject() const {
    if (!value_.is_object()) fail("expected an object, got " + describe(value_));
}

void JsonReader::rejectUnknownKeys(std::initializer_list<std::string_view> known) const {
    requireObject();
    for (auto it = value_.begin(); it != value_.end(); ++it) {
        bool ok = false;
        for (std::string_view k : known) ok = ok || it.key() == k;
        if (!ok) {
            std::string list;
            for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
            throw InputError(file_, path_.empty() ? it.key() : path_ + "." + it.key(),
                             "unknown key (expected one of: " + list + ")");
        }
    }
}

double JsonReader::number() const {
    if (!value_.is_number()) fail("expected a number, got " + describe(value_));
    double v = value_.get<double>();
    if (!std::isfinite(v)) fail("expected a finite number");
    return v;
}

double JsonReader::numberInRange(double lo, double hi, bool loInclusive, bool hiInclusive) const {
    double v = number();
    bool ok = (loInclusive ? v >= lo : v > lo) && (hiInclusive ? v <= hi : v < hi);
    if (!ok) {
        auto bound = [](double b) {
            char text[32];
            std::snprintf(text, sizeof text, "%g", b);
            return std::string(text);
        };
        // An upper bound of 1e300 or more stands for "no upper bound" in messages.
        if (hi >= 1e300) {
            fail("must be " + std::string(loInclusive ? ">= " : "> ") + bound(lo) + ", got " + describe(value_));
        }
        fail("must be in " + std::string(loInclusive ? "[" : "(") + bound(lo) + ", " + bound(hi) +
             (hiInclusive ? "]" : ")") + ", got " + describe(value_));
    }
    return v;
}

int JsonReader::integerInRange(int lo, int hi) const {
    if (!value_.is_number_integer()) fail("expected an integer, got " + describe(value_));
    auto v = value_.get<long long>();
    if (v < lo || v > hi) {
        fail("must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + describe(value_));
    }
    return static_cast<int>(v);
}

bool JsonReader::boolean() const {
    if (!value_.is_boolean()) fail("expected true or false, got " + describe(value_));
    return value_.get<bool>();
}

std::string JsonReader::string() const {
    if (!value_.is_string()) fail("expected a string, got " + describe(value_));
    return value_.get<std::string>();
}

std::vector<double> JsonReader::numbers() const {
    std::size_t n = arraySize();
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(element(i).number());
    return out;
}

Vec3d JsonReader::vec3() const {
    if (!value_.is_array() || value_.size() != 3) fail("expected an array of 3 numbers, got " + describe(value_));
    return {element(0).number(), element(1).number(), element(2).number()};
}

Vec4f JsonReader::colorSrgb() const {
    if (!value_.is_string()) fail("expected a colour '#RRGGBB', got " + describe(value_));
    auto c = parseHexColor(value_.get<std::string>());
    if (!c) fail("expected a colour '#RRGGBB' or '#RRGGBBAA', got " + describe(value_));
    return *c;
}

}  // namespace rasterpipe
