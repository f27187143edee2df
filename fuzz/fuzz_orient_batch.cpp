// Fuzz target: `rasterpipe orient --batch` must answer every input line, however malformed,
// with exactly one line that is a JSON object — the requested representations, each an
// array of finite numbers, or {"error": "..."} — and never crash, throw or hang. Any other
// answer aborts. The input is split into lines as runBatch splits standard input.
//
// Built with libFuzzer (RASTERPIPE_BUILD_FUZZERS=ON) and as a replay driver that runs
// fuzz/corpus/orient_batch and fuzz/regressions/orient_batch under ctest (fuzz/CMakeLists.txt).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "src/cli/orient_batch.hpp"

namespace {

[[noreturn]] void fail(const char* what, std::string_view line, const std::string& answer) {
    std::fprintf(stderr, "fuzz_orient_batch: %s\n  line:   %.*s\n  answer: %s\n", what, static_cast<int>(line.size()),
                 line.data(), answer.c_str());
    std::abort();
}

void checkAnswer(std::string_view line, const std::string& answer) {
    if (answer.find('\n') != std::string::npos) fail("the answer is more than one line", line, answer);
    nlohmann::json parsed = nlohmann::json::parse(answer, nullptr, false);
    if (parsed.is_discarded()) fail("the answer is not JSON", line, answer);
    if (!parsed.is_object()) fail("the answer is not a JSON object", line, answer);
    if (parsed.contains("error")) {
        if (!parsed["error"].is_string()) fail("\"error\" is not a string", line, answer);
        return;
    }
    for (auto it = parsed.begin(); it != parsed.end(); ++it) {
        if (it.key() == "id") continue;
        if (!it->is_array() || it->empty()) fail("a representation is not an array of numbers", line, answer);
        for (const auto& value : *it)
            if (!value.is_number() || !std::isfinite(value.get<double>())) fail("a value is not a finite number", line, answer);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view input(reinterpret_cast<const char*>(data), size);
    while (!input.empty()) {
        std::size_t end = input.find('\n');
        std::string_view line = input.substr(0, end);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        checkAnswer(line, rasterpipe::cli::batchLine(line));
        if (end == std::string_view::npos) break;
        input.remove_prefix(end + 1);
    }
    return 0;
}
