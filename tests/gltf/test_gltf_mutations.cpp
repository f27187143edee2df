// Structured mutations of valid glTF files: every integer of the JSON (indices, counts,
// offsets, strides, component types, modes) is replaced, one at a time and a few at a time,
// by values around and beyond its valid range. Each load must either succeed or throw
// InputError; anything else (another exception, a crash, and under the asan preset an
// out-of-bounds read) fails. The mutations are deterministic (fixed seed), so a failure
// reproduces.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {
namespace {

void collectIntegers(nlohmann::json& node, std::vector<nlohmann::json*>& out) {
    if (node.is_number_integer()) {
        out.push_back(&node);
    } else if (node.is_object() || node.is_array()) {
        for (auto& child : node) collectIntegers(child, out);
    }
}

// Loads `document` from a file; returns "ok", "input error", or the unexpected exception.
std::string tryLoad(const nlohmann::json& document, const std::filesystem::path& path) {
    {
        std::ofstream out(path);
        out << document.dump();
    }
    try {
        loadGltfScene(path);
        return "ok";
    } catch (const InputError&) {
        return "input error";
    } catch (const std::exception& e) {
        return std::string("unexpected exception: ") + e.what();
    }
}

class GltfMutations : public ::testing::TestWithParam<const char*> {};

TEST_P(GltfMutations, NeverCrashNeverAnythingButInputError) {
    const std::string source = std::string(RASTERPIPE_SOURCE_DIR) + "/scenes/gltf/" + GetParam();
    std::ifstream in(source);
    const nlohmann::json original = nlohmann::json::parse(in);
    const std::filesystem::path path =
        std::filesystem::path(RASTERPIPE_BINARY_DIR) / (std::string("mutated-") + GetParam());
    const std::int64_t kValues[] = {-1, 0, 1, 2, 3, 4, 5, 7, 63, 255, 4096, 5121, 5126, 65535, 1 << 20, 2147483647,
                                    4294967295LL};
    std::mt19937 random(20261214);
    std::size_t loads = 0, rejected = 0;
    nlohmann::json document = original;
    std::vector<nlohmann::json*> integers;
    collectIntegers(document, integers);
    const std::size_t n = integers.size();
    // One integer at a time, each with a few values.
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) {
            nlohmann::json copy = original;
            std::vector<nlohmann::json*> slots;
            collectIntegers(copy, slots);
            *slots[i] = kValues[random() % std::size(kValues)];
            std::string result = tryLoad(copy, path);
            ++loads;
            if (result == "input error") ++rejected;
            ASSERT_TRUE(result == "ok" || result == "input error") << "integer " << i << ": " << result;
        }
    }
    // Several at once.
    for (int round = 0; round < 100; ++round) {
        nlohmann::json copy = original;
        std::vector<nlohmann::json*> slots;
        collectIntegers(copy, slots);
        for (int k = 0; k < 4; ++k) *slots[random() % slots.size()] = kValues[random() % std::size(kValues)];
        std::string result = tryLoad(copy, path);
        ++loads;
        if (result == "input error") ++rejected;
        ASSERT_TRUE(result == "ok" || result == "input error") << "round " << round << ": " << result;
    }
    std::filesystem::remove(path);
    std::cout << GetParam() << ": " << loads << " mutated loads, " << rejected << " rejected with InputError\n";
    EXPECT_GT(rejected, loads / 4);  // the mutations do reach the checks
}

INSTANTIATE_TEST_SUITE_P(Files, GltfMutations,
                         ::testing::Values("component_types.gltf", "sparse.gltf", "texture_transform.gltf",
                                           "primitive_modes.gltf", "hierarchy.gltf"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                             std::string name = info.param;
                             return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace rasterpipe
