// json_diff ACTUAL EXPECTED: compares two JSON files value by value (numbers exactly, as
// parsed; object members by name, arrays by position) and prints the JSON pointer of each
// difference. Exit 0 equal, 1 different, 2 unreadable. The debugger prints its numbers with a
// fixed 9 significant digits, so exact comparison is the right one for its golden files.
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

int differences = 0;
constexpr int kMaxReported = 25;

void report(const std::string& path, const std::string& what) {
    if (++differences <= kMaxReported) std::cout << (path.empty() ? "/" : path) << ": " << what << "\n";
}

void compare(const nlohmann::json& actual, const nlohmann::json& expected, const std::string& path) {
    if (actual.type() != expected.type() && !(actual.is_number() && expected.is_number())) {
        report(path, "type " + std::string(actual.type_name()) + ", expected " + expected.type_name());
        return;
    }
    if (actual.is_object()) {
        for (const auto& [key, value] : expected.items()) {
            if (!actual.contains(key)) report(path + "/" + key, "missing");
            else compare(actual.at(key), value, path + "/" + key);
        }
        for (const auto& [key, value] : actual.items())
            if (!expected.contains(key)) report(path + "/" + key, "unexpected member");
    } else if (actual.is_array()) {
        if (actual.size() != expected.size()) {
            report(path, std::to_string(actual.size()) + " elements, expected " + std::to_string(expected.size()));
        }
        for (std::size_t i = 0; i < std::min(actual.size(), expected.size()); ++i)
            compare(actual[i], expected[i], path + "/" + std::to_string(i));
    } else if (actual != expected) {
        report(path, actual.dump() + ", expected " + expected.dump());
    }
}

bool read(const char* file, nlohmann::json& out) {
    std::ifstream in(file);
    if (!in) {
        std::cerr << "json_diff: cannot read " << file << "\n";
        return false;
    }
    try {
        out = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        std::cerr << "json_diff: " << file << ": " << e.what() << "\n";
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: json_diff ACTUAL EXPECTED\n";
        return 2;
    }
    nlohmann::json actual, expected;
    if (!read(argv[1], actual) || !read(argv[2], expected)) return 2;
    compare(actual, expected, "");
    if (differences > kMaxReported) std::cout << "... " << differences - kMaxReported << " more differences\n";
    if (differences) std::cout << differences << " differences between " << argv[1] << " and " << argv[2] << "\n";
    return differences ? 1 : 0;
}
