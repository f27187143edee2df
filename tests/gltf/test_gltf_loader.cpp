// The glTF loader against values worked out by hand from tools/make-gltf-test-scenes (which
// wrote scenes/gltf/), and against the formulas of the glTF 2.0 specification.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/transforms.hpp>

namespace rasterpipe {
namespace {

std::string scene(const std::string& name) { return std::string(RASTERPIPE_SOURCE_DIR) + "/scenes/gltf/" + name; }

// Float inputs read exactly, so values built from float literals compare to 1e-6 (the
// generator's decimal literals round to float: about 6e-8 relative).
constexpr double kFloatTolerance = 1e-6;

TEST(GltfLoader, PrimitiveModesExpandToListsInSpecOrder) {
    GltfContent c = loadGltfContent(scene("primitive_modes.gltf"));
    ASSERT_EQ(c.instances.size(), 7u);
    const auto& points = *c.instances[0].mesh;
    EXPECT_EQ(points.topology, Topology::Points);
    EXPECT_EQ(points.indices.size(), 25u);
    const auto& lines = *c.instances[1].mesh;
    EXPECT_EQ(lines.topology, Topology::Lines);
    EXPECT_EQ(lines.indices.size(), 6u);
    // LINE_LOOP of 5 vertices: 5 segments, the last one closing 4 → 0.
    const auto& loop = *c.instances[2].mesh;
    ASSERT_EQ(loop.indices.size(), 10u);
    EXPECT_EQ(loop.indices[8], 4u);
    EXPECT_EQ(loop.indices[9], 0u);
    // LINE_STRIP of 6 vertices: 5 segments.
    EXPECT_EQ(c.instances[3].mesh->indices.size(), 10u);
    // TRIANGLES, indexed with UNSIGNED_INT: 0 1 2 3 5 4.
    EXPECT_EQ(c.instances[4].mesh->indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 5, 4}));
    // TRIANGLE_STRIP of 8: §3.7.2.1 p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2−i%2)}}.
    const auto& strip = c.instances[5].mesh->indices;
    ASSERT_EQ(strip.size(), 18u);
    EXPECT_EQ((std::vector<std::uint32_t>(strip.begin(), strip.begin() + 6)), (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2}));
    // TRIANGLE_FAN of 8: p_i = {v_{i+1}, v_{i+2}, v_0}.
    const auto& fan = c.instances[6].mesh->indices;
    ASSERT_EQ(fan.size(), 18u);
    EXPECT_EQ((std::vector<std::uint32_t>(fan.begin(), fan.begin() + 6)), (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0}));
}

TEST(GltfLoader, EveryComponentTypeAndNormalization) {
    GltfContent c = loadGltfContent(scene("component_types.gltf"));
    ASSERT_EQ(c.instances.size(), 8u);
    // BYTE positions, not normalized: the integers themselves.
    EXPECT_EQ(c.instances[1].mesh->vertices[0].position, (Vec3d{-80, -80, 0}));
    // USHORT normalized colour 32768 → 32768 / 65535 (§3.11).
    EXPECT_NEAR(c.instances[1].mesh->vertices[0].color.y, 32768.0 / 65535.0, 1e-7);
    // UBYTE normalized position 255 → 1.
    EXPECT_EQ(c.instances[2].mesh->vertices[2].position, (Vec3d{1, 1, 0}));
    // SHORT normalized: 32767 → 1, −32767 → −1.
    EXPECT_EQ(c.instances[3].mesh->vertices[0].position, (Vec3d{-1, -1, 0}));
    // BYTE normalized texcoord −127 → −1; UBYTE normalized colour 255 → 1.
    EXPECT_FLOAT_EQ(c.instances[4].mesh->vertices[0].texcoord.x, -1.0f);
    EXPECT_FLOAT_EQ(c.instances[0].mesh->vertices[0].color.x, 1.0f);
    // The interleaved view: vertex 1 is position (0.8, −0.8, 0), colour (0, 255, 64)/255.
    const auto& v = c.instances[6].mesh->vertices[1];
    EXPECT_NEAR(v.position.x, 0.8, kFloatTolerance);
    EXPECT_NEAR(v.position.y, -0.8, kFloatTolerance);
    EXPECT_NEAR(v.color.z, 64.0 / 255.0, 1e-7);
    EXPECT_FLOAT_EQ(v.color.w, 1.0f);
    // Non-indexed primitives get 0 … n−1.
    EXPECT_EQ(c.instances[3].mesh->indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
}

TEST(GltfLoader, SparseAccessorsSubstituteAndZeroInitialise) {
    GltfContent c = loadGltfContent(scene("sparse.gltf"));
    ASSERT_EQ(c.instances.size(), 2u);
    const auto& grid = c.instances[0].mesh->vertices;
    ASSERT_EQ(grid.size(), 25u);
    EXPECT_NEAR(grid[6].position.x, -0.6, kFloatTolerance);   // moved by sparse
    EXPECT_NEAR(grid[7].position.x, -1.6 + 0.8 * 2, kFloatTolerance);  // untouched
    EXPECT_EQ(grid[4].color, (Vec4f{0, 1, 0, 1}));
    EXPECT_NEAR(grid[5].color.z, 0.8f, 1e-7);
    // No buffer view: zeros, then the sparse values.
    const auto& tri = c.instances[1].mesh->vertices;
    EXPECT_EQ(tri[1].position, (Vec3d{2, -1, 0}));
    EXPECT_EQ(tri[0].color, (Vec4f{0, 0, 0, 1}));
    EXPECT_EQ(tri[2].color, (Vec4f{1, 0.5f, 0, 1}));
}

TEST(GltfLoader, CamerasUseTheSpecificationsMatrices) {
    GltfLoadOptions options;
    Scene perspective = loadGltfScene(scene("cameras.gltf"), options);
    // §3.10.3.1 finite: a = 4/3, y = 0.7, n = 0.5, f = 50.
    const double a = 4.0 / 3.0, y = 0.7, n = 0.5, f = 50;
    Mat4d p = perspective.camera.projection(2.0);  // the camera's aspectRatio wins over the viewport's
    const double t = std::tan(0.5 * y);
    EXPECT_NEAR(p.m[0][0], 1 / (a * t), 1e-12);
    EXPECT_NEAR(p.m[1][1], 1 / t, 1e-12);
    EXPECT_NEAR(p.m[2][2], (f + n) / (n - f), 1e-12);
    EXPECT_NEAR(p.m[2][3], 2 * f * n / (n - f), 1e-12);
    EXPECT_EQ(p.m[3][2], -1);
    EXPECT_EQ(perspective.width, 640);
    EXPECT_EQ(perspective.height, 480);

    options.camera = "orthographic";
    Mat4d o = loadGltfScene(scene("cameras.gltf"), options).camera.projection(1.0);
    // §3.10.3.2: r = xmag = 4, t = ymag = 3.
    EXPECT_NEAR(o.m[0][0], 1 / 4.0, 1e-12);
    EXPECT_NEAR(o.m[1][1], 1 / 3.0, 1e-12);
    EXPECT_NEAR(o.m[2][2], 2 / (n - f), 1e-12);
    EXPECT_NEAR(o.m[2][3], (f + n) / (n - f), 1e-12);
    EXPECT_EQ(o.m[3][3], 1);

    options.camera = "2";  // by index: the infinite one (zfar absent)
    Mat4d inf = loadGltfScene(scene("cameras.gltf"), options).camera.projection(1.0);
    EXPECT_EQ(inf.m[2][2], -1);
    EXPECT_NEAR(inf.m[2][3], -2 * n, 1e-12);

    // The camera node: translation (0, 1.2, 6), rotated −8° about x.
    const Mat4d& world = perspective.camera.cameraToWorld;
    EXPECT_NEAR(world.m[1][3], 1.2, 1e-6);
    EXPECT_NEAR(world.m[1][1], std::cos(-8 * std::numbers::pi / 180), 1e-6);

    options.camera = "no such camera";
    EXPECT_THROW(loadGltfScene(scene("cameras.gltf"), options), InputError);
}

TEST(GltfLoader, HierarchyComposesTrsAndMatrixNodesInDouble) {
    GltfContent c = loadGltfContent(scene("hierarchy.gltf"));
    ASSERT_EQ(c.instances.size(), 5u);
    // Parent: T(−1.5, −0.6, 0) · R(30° about (1,1,0)) · S(1.6, 0.6, 1).
    Mat4d parent = translate(Vec3d{-1.5, -0.6, 0}) * rotateAxisAngle(Vec3d{1, 1, 0}, 30 * std::numbers::pi / 180) *
                   scale(Vec3d{1.6, 0.6, 1.0});
    // The matrix child: rotate 30° about z, then translate (0, 1.4, 0); its child T(1.2,0,0)·S(0.5).
    Mat4d matrixChild = translate(Vec3d{0, 1.4, 0}) * rotateZ(30 * std::numbers::pi / 180);
    Mat4d grandchild = parent * matrixChild * translate(Vec3d{1.2, 0, 0}) * scale(Vec3d{0.5, 0.5, 0.5});
    const MeshInstance* found = nullptr;
    for (const auto& i : c.instances)
        if (i.name == "grandchild") found = &i;
    ASSERT_NE(found, nullptr);
    for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(found->modelToWorld.m[r][k], grandchild.m[r][k], 1e-6) << r << "," << k;
    // Instances of one mesh share one ObjectSpaceMesh.
    EXPECT_EQ(c.instances[0].mesh, c.instances[1].mesh);
}

TEST(GltfLoader, MaterialsAndExtensions) {
    GltfContent alpha = loadGltfContent(scene("alpha_modes.gltf"));
    EXPECT_EQ(alpha.instances[1].material.alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(alpha.instances[1].material.alphaCutoff, 0.5f);
    EXPECT_EQ(alpha.instances[3].material.alphaMode, AlphaMode::Blend);
    EXPECT_TRUE(alpha.instances[0].material.unlit());
    // The texture: 16 × 16 sRGB 235 → linear, with a mip chain down to 1 × 1 (5 levels).
    const auto& texture = alpha.instances[0].material.baseColorTexture;
    ASSERT_TRUE(texture);
    ASSERT_EQ(texture.texture->levels.size(), 5u);
    const double encoded = 235 / 255.0;
    EXPECT_NEAR(texture.texture->levels[0].texels[0].x, std::pow((encoded + 0.055) / 1.055, 2.4), 1e-6);
    // Level 4 (1 × 1) is the mean of a half-and-half checker, in linear light.
    const double dark = std::pow((90 / 255.0 + 0.055) / 1.055, 2.4);
    EXPECT_NEAR(texture.texture->levels[4].texels[0].x, (std::pow((encoded + 0.055) / 1.055, 2.4) + dark) / 2, 1e-5);

    GltfContent transform = loadGltfContent(scene("texture_transform.gltf"));
    const auto& rotated = transform.instances[2].material.baseColorTexture;
    EXPECT_TRUE(rotated.transform.present);
    EXPECT_NEAR(rotated.transform.rotation, std::numbers::pi / 6, 1e-6);
    EXPECT_EQ(transform.instances[5].material.baseColorTexture.texcoordSet, 1);

    GltfContent sampler = loadGltfContent(scene("sampler_wrap.gltf"));
    EXPECT_EQ(sampler.instances[1].material.baseColorTexture.sampler.wrapS, TextureWrap::ClampToEdge);
    EXPECT_EQ(sampler.instances[2].material.baseColorTexture.sampler.wrapT, TextureWrap::MirroredRepeat);
    EXPECT_EQ(sampler.instances[0].material.baseColorTexture.sampler.minFilter, TextureFilter::Nearest);

    GltfContent lit = loadGltfContent(scene("lights.gltf"));
    ASSERT_EQ(lit.lights.size(), 2u);
    EXPECT_EQ(lit.lights[0].kind, Light::Kind::Directional);
    EXPECT_EQ(lit.lights[1].kind, Light::Kind::Point);
    EXPECT_NEAR(lit.lights[1].position.y, 1.2, 1e-6);
    EXPECT_FALSE(lit.instances[0].material.unlit());
    EXPECT_EQ(lit.instances[1].material.emissiveFactor, (Vec3f{1, 0.4f, 0}));
}

TEST(GltfLoader, ContainersGlbAndExternalFilesLoadTheSameScene) {
    GltfContent text = loadGltfContent(scene("unlit.gltf"));
    GltfContent binary = loadGltfContent(scene("unlit.glb"));
    ASSERT_EQ(text.instances.size(), binary.instances.size());
    for (std::size_t i = 0; i < text.instances.size(); ++i) {
        EXPECT_EQ(text.instances[i].mesh->vertices.size(), binary.instances[i].mesh->vertices.size());
        EXPECT_EQ(text.instances[i].mesh->vertices[2].position, binary.instances[i].mesh->vertices[2].position);
    }
    GltfContent external = loadGltfContent(scene("external_files.gltf"));
    ASSERT_EQ(external.instances.size(), 1u);
    ASSERT_TRUE(external.instances[0].material.baseColorTexture);
    EXPECT_EQ(external.instances[0].material.baseColorTexture.texture->levels[0].width, 8);
    EXPECT_TRUE(external.warnings.empty());
}

TEST(GltfLoader, MissingTextureWarnsAndFallsBackToNoTexture) {
    GltfContent c = loadGltfContent(scene("missing_texture.gltf"));
    ASSERT_EQ(c.instances.size(), 1u);
    EXPECT_FALSE(c.instances[0].material.baseColorTexture);
    bool named = false;
    for (const auto& w : c.warnings) named = named || w.find("images[0]") != std::string::npos;
    EXPECT_TRUE(named);
}

TEST(GltfLoader, ExporterStyleFileWithTwoScenes) {
    const std::string file = scene("blender_like.glb");
    GltfContent first = loadGltfContent(file);
    ASSERT_EQ(first.instances.size(), 2u);  // the cube and the lamp bulb; lights and the rig draw nothing
    ASSERT_EQ(first.cameras.size(), 1u);
    EXPECT_EQ(first.cameras[0].name, "Camera");
    EXPECT_EQ(first.lights.size(), 2u);
    // The cube's material: the base colour texture is used; normal and occlusion maps are ignored.
    EXPECT_TRUE(first.instances[0].material.baseColorTexture);
    EXPECT_FALSE(first.instances[0].material.unlit());
    // KHR_materials_emissive_strength multiplies the emissive factor: (1, 0.8, 0.4) × 0.8.
    EXPECT_NEAR(first.instances[1].material.emissiveFactor.y, 0.64f, 1e-6);
    // The camera sits 8 units from the rig's centre, looking at it.
    const Mat4d& c = first.cameras[0].camera.cameraToWorld;
    EXPECT_NEAR(length(c.translation()), 8.0, 1e-9);
    Vec3d forward = transformDirection(c, Vec3d{0, 0, -1});
    EXPECT_NEAR(dot(normalize(forward), normalize(-c.translation())), 1.0, 1e-9);

    GltfLoadOptions options;
    options.sceneIndex = 1;
    Scene second = loadGltfScene(file, options);
    ASSERT_EQ(second.instances.size(), 1u);
    EXPECT_EQ(second.instances[0].name, "Other");
    EXPECT_TRUE(second.lights.empty());  // the lights are nodes of scene 0 only
}

TEST(GltfLoader, AutomaticCameraFramesTheBoundingSphere) {
    GltfContent c = loadGltfContent(scene("hierarchy.gltf"));
    const double aspect = 4.0 / 3.0;
    Camera camera = frameBoundingSphere(c.instances, aspect);
    Mat4d toClip = camera.projection(aspect) * camera.worldToEye();
    // Every vertex lands inside the NDC cube, and the picture is not tiny: some vertex lies
    // beyond half of the frame (the sphere fits the smaller field of view).
    double widest = 0;
    for (const auto& i : c.instances) {
        for (const auto& v : i.mesh->vertices) {
            Vec4d p = toClip * Vec4d(transformPoint(i.modelToWorld, v.position), 1.0);
            Vec3d ndc = p.xyz() / p.w;
            EXPECT_LE(std::abs(ndc.x), 1.0);
            EXPECT_LE(std::abs(ndc.y), 1.0);
            EXPECT_LE(std::abs(ndc.z), 1.0);
            widest = std::max({widest, std::abs(ndc.x), std::abs(ndc.y)});
        }
    }
    EXPECT_GT(widest, 0.5);
}

}  // namespace
}  // namespace rasterpipe
