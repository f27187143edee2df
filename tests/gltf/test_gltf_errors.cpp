// Bad glTF files (scenes/gltf/bad/, written by tools/make-gltf-test-scenes): each must be
// rejected with an InputError that names the file and the element at fault, never a crash
// or an out-of-bounds read (run under the sanitizer preset to see the latter).
#include <string>

#include <gtest/gtest.h>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {
namespace {

struct BadFile {
    const char* file;
    const char* place;    // must appear in the message ("" when the whole file is at fault)
    const char* problem;  // a word of the problem
};

class GltfBadInput : public ::testing::TestWithParam<BadFile> {};

TEST_P(GltfBadInput, IsRejectedNamingTheElement) {
    const BadFile& bad = GetParam();
    const std::string path = std::string(RASTERPIPE_SOURCE_DIR) + "/scenes/gltf/bad/" + bad.file;
    try {
        loadGltfScene(path);
        FAIL() << bad.file << " was accepted";
    } catch (const InputError& error) {
        std::string message = error.what();
        EXPECT_EQ(error.file(), path);
        EXPECT_NE(message.find(bad.place), std::string::npos) << message;
        EXPECT_NE(message.find(bad.problem), std::string::npos) << message;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Files, GltfBadInput,
    ::testing::Values(BadFile{"accessor_outside_buffer.gltf", "accessors[0]", "do not fit"},
                      BadFile{"index_beyond_vertices.gltf", "meshes[0].primitives[0].indices", "beyond the vertex count"},
                      BadFile{"node_cycle.gltf", "nodes[", "cycle"},
                      BadFile{"absurd_count.gltf", "accessors[2]", "absurd"},
                      BadFile{"missing_buffer_file.gltf", "", "no-such-buffer.bin"},
                      BadFile{"unsupported_required_extension.gltf", "extensionsRequired[0]", "KHR_draco_mesh_compression"},
                      BadFile{"view_outside_buffer.gltf", "bufferViews[0]", "outside"},
                      BadFile{"bad_mesh_index.gltf", "nodes[0].mesh", "does not exist"},
                      BadFile{"invalid_json.gltf", "", "tinygltf rejects"},
                      BadFile{"truncated.glb", "header.length", "truncated"}),
    [](const ::testing::TestParamInfo<BadFile>& info) {
        std::string name = info.param.file;
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        return name;
    });

TEST(GltfBadInput, MissingFileAndUnknownScene) {
    EXPECT_THROW(loadGltfScene("/nonexistent/model.gltf"), InputError);
    GltfLoadOptions options;
    options.sceneIndex = 3;
    try {
        loadGltfScene(std::string(RASTERPIPE_SOURCE_DIR) + "/scenes/gltf/unlit.gltf", options);
        FAIL();
    } catch (const InputError& error) {
        EXPECT_EQ(error.place(), "--scene");
    }
}

}  // namespace
}  // namespace rasterpipe
