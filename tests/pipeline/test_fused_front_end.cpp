// The fused front end (src/pipeline/fused_front_end.hpp) against the stepwise one, which runs
// every named stage: for random scenes built to reach every branch — triangles inside, outside
// one plane, across the near and side planes, behind the eye, with w near zero, non-finite
// and huge coordinates, mirrored and double-sided instances, meshes of more than one parallel
// piece — both must hand the back end the same screen triangles, bit for bit and in the same
// order, and count the same.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/raster/raster_backend.hpp>
#include <rasterpipe/scene/primitives.hpp>

using namespace rasterpipe;

namespace {

// Records what it is asked to draw, and draws nothing.
class RecordingBackend final : public RasterBackend {
public:
    const char* name() const override { return "recording"; }
    RasterStatistics drawTriangles(std::span<const ScreenTriangle> triangles, const DrawState&, Framebuffer&) override {
        drawn.emplace_back(triangles.begin(), triangles.end());
        return {};
    }
    std::vector<std::vector<ScreenTriangle>> drawn;
};

template <class T>
bool sameBits(const T& a, const T& b) {
    return std::bit_cast<std::array<unsigned char, sizeof(T)>>(a) == std::bit_cast<std::array<unsigned char, sizeof(T)>>(b);
}

// Field by field (not the padding), every double and float by its bits: −0 ≠ +0, NaN = NaN.
void expectSameTriangle(const ScreenTriangle& a, const ScreenTriangle& b, std::size_t index) {
    for (int k = 0; k < 3; ++k) {
        const ScreenVertex& va = a.vertices[static_cast<std::size_t>(k)];
        const ScreenVertex& vb = b.vertices[static_cast<std::size_t>(k)];
        EXPECT_TRUE(sameBits(va.position.x, vb.position.x) && sameBits(va.position.y, vb.position.y))
            << "triangle " << index << " vertex " << k << ": (" << va.position.x << ", " << va.position.y << ") vs ("
            << vb.position.x << ", " << vb.position.y << ")";
        EXPECT_TRUE(sameBits(va.depth, vb.depth)) << "triangle " << index << " vertex " << k;
        EXPECT_TRUE(sameBits(va.inverseW, vb.inverseW)) << "triangle " << index << " vertex " << k;
        EXPECT_TRUE(sameBits(va.varyings.values, vb.varyings.values)) << "triangle " << index << " vertex " << k;
    }
    EXPECT_TRUE(sameBits(a.faceNormal.x, b.faceNormal.x) && sameBits(a.faceNormal.y, b.faceNormal.y) &&
                sameBits(a.faceNormal.z, b.faceNormal.z))
        << "triangle " << index;
    EXPECT_EQ(a.mirrored, b.mirrored) << "triangle " << index;
    EXPECT_EQ(a.frontFacing, b.frontFacing) << "triangle " << index;
    EXPECT_EQ(a.primitiveIndex, b.primitiveIndex) << "triangle " << index;
}

void expectSameCounts(const PipelineCounts& a, const PipelineCounts& b) {
    EXPECT_EQ(a.trianglesSubmitted, b.trianglesSubmitted);
    EXPECT_EQ(a.trianglesTriviallyAccepted, b.trianglesTriviallyAccepted);
    EXPECT_EQ(a.trianglesTriviallyRejected, b.trianglesTriviallyRejected);
    EXPECT_EQ(a.trianglesClipped, b.trianglesClipped);
    EXPECT_EQ(a.trianglesClippedAway, b.trianglesClippedAway);
    EXPECT_EQ(a.fanPieces, b.fanPieces);
    EXPECT_EQ(a.piecesBackFacing, b.piecesBackFacing);
    EXPECT_EQ(a.piecesDegenerate, b.piecesDegenerate);
    EXPECT_EQ(a.screenTrianglesDrawn, b.screenTrianglesDrawn);
    EXPECT_EQ(a.primitivesNonFinite, b.primitivesNonFinite);
}

struct Recorded {
    std::vector<std::vector<ScreenTriangle>> drawn;
    PipelineCounts counts;
};

Recorded recordFrontEnd(const Scene& scene, FrontEnd frontEnd, Precision precision = Precision::Double) {
    RecordingBackend backend;
    RenderOptions options;
    options.backend = &backend;
    options.frontEnd = frontEnd;
    options.precision = precision;
    RenderResult result = renderScene(scene, options);
    return {std::move(backend.drawn), result.counts};
}

void expectSameFrontEnds(const Scene& scene, Precision precision = Precision::Double) {
    const Recorded stepwise = recordFrontEnd(scene, FrontEnd::Stepwise, precision);
    const Recorded fused = recordFrontEnd(scene, FrontEnd::Fused, precision);
    expectSameCounts(stepwise.counts, fused.counts);
    ASSERT_EQ(stepwise.drawn.size(), fused.drawn.size());
    for (std::size_t d = 0; d < stepwise.drawn.size(); ++d) {
        ASSERT_EQ(stepwise.drawn[d].size(), fused.drawn[d].size()) << "draw " << d;
        for (std::size_t t = 0; t < stepwise.drawn[d].size(); ++t) expectSameTriangle(stepwise.drawn[d][t], fused.drawn[d][t], t);
    }
}

Scene cameraScene(int width, int height) {
    Scene s;
    s.width = width;
    s.height = height;
    s.camera.cameraToWorld = lookAtCameraToWorld(Vec3d{0, 0, 0}, Vec3d{0, 0, -1}, Vec3d{0, 1, 0});
    s.camera.yfov = 1.0;
    s.camera.znear = 0.1;
    s.camera.zfar = 100;
    return s;
}

MeshInstance instanceOf(ObjectSpaceMesh mesh, const Mat4d& model, bool doubleSided) {
    MeshInstance i;
    i.mesh = std::make_shared<ObjectSpaceMesh>(std::move(mesh));
    i.modelToWorld = model;
    i.material.shading = ShadingModel::Unlit;
    i.material.doubleSided = doubleSided;
    return i;
}

// A soup of `count` triangles whose vertices are shared at random, all around the eye
// (in front, beside, behind), so that every clipping case occurs; some vertices get the
// special values the fused front end must send down the named stages.
ObjectSpaceMesh randomSoup(std::mt19937& random, std::size_t vertexCount, std::size_t triangleCount, bool specials) {
    std::uniform_real_distribution<double> around(-12.0, 12.0);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    ObjectSpaceMesh mesh;
    for (std::size_t i = 0; i < vertexCount; ++i) {
        ObjectSpaceVertex v;
        v.position = Vec3d{around(random), around(random), around(random) - 8.0};
        v.normal = Vec3d{around(random), around(random), around(random)};
        v.color = Vec4f{unit(random), unit(random), unit(random), 1.0f};
        v.texcoord = Vec2f{unit(random), unit(random)};
        v.tangent = Vec4f{unit(random), unit(random), unit(random), unit(random) < 0.5f ? -1.0f : 1.0f};
        mesh.vertices.push_back(v);
    }
    if (specials) {
        const double inf = std::numeric_limits<double>::infinity();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        mesh.vertices[0].position = Vec3d{nan, 0, -2};
        mesh.vertices[1].position = Vec3d{inf, 1, -3};
        mesh.vertices[2].position = Vec3d{1e200, 1e200, -1e200};
        mesh.vertices[3].position = Vec3d{0, 0, 0};      // at the eye: w = 0
        mesh.vertices[4].position = Vec3d{0, 0, -1e-300};  // just in front of the eye: w = 1e-300, outside the near plane
        mesh.vertices[5].color = Vec4f{std::numeric_limits<float>::quiet_NaN(), 0, 0, 1};
        mesh.vertices[6].position = Vec3d{1e-310, -1e-310, -5};  // denormal
        mesh.vertices[7].position = Vec3d{0.5, 0.5, -0.1};        // on the near plane
    }
    std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(vertexCount - 1));
    for (std::size_t t = 0; t < triangleCount; ++t)
        for (int k = 0; k < 3; ++k) mesh.indices.push_back(pick(random));
    return mesh;
}

}  // namespace

TEST(FusedFrontEnd, RandomSoupsAroundTheEyeMatchTheStepwiseStages) {
    std::mt19937 random(20261218);
    for (int round = 0; round < 12; ++round) {
        Scene s = cameraScene(160 + round * 13, 90 + round * 7);
        const bool mirrored = round % 3 == 1;
        const Mat4d model = mirrored ? scale(Vec3d{-1, 1, 1}) : (round % 3 == 2 ? rotateY(0.3 * round) : Mat4d::identity());
        s.instances.push_back(instanceOf(randomSoup(random, 600, 3000, round % 2 == 0), model, round % 4 == 3));
        s.instances.push_back(instanceOf(randomSoup(random, 40, 30, true), translate(Vec3d{0.5, 0, 0}), round % 2 == 1));
        SCOPED_TRACE("round " + std::to_string(round));
        expectSameFrontEnds(s);
    }
}

TEST(FusedFrontEnd, LargeMeshInManyParallelPiecesMatchesTheStepwiseStages) {
    Scene s = cameraScene(320, 200);
    // A sphere around the eye's path: half of it beside and behind the camera, cut by the
    // near plane, 40 000 triangles (about 20 pieces of kTrianglesPerTask).
    s.instances.push_back(instanceOf(makeUvSphere(200, 100), translate(Vec3d{0.3, -0.2, -0.5}) * scale(Vec3d{2, 2, 2}), false));
    s.instances.push_back(instanceOf(makeUvSphere(100, 50), translate(Vec3d{0, 0, -6}), true));
    expectSameFrontEnds(s);
    expectSameFrontEnds(s, Precision::Float);
}

TEST(FusedFrontEnd, CountsEveryFateOfATriangle) {
    // The comparison above means something only if every branch is taken: check that the
    // scenes reach trivial accept and reject, clipping, clipping away, back faces and the
    // non-finite guard.
    std::mt19937 random(7);
    Scene s = cameraScene(200, 120);
    s.instances.push_back(instanceOf(randomSoup(random, 600, 3000, true), Mat4d::identity(), false));
    const Recorded fused = recordFrontEnd(s, FrontEnd::Fused);
    EXPECT_GT(fused.counts.trianglesTriviallyAccepted, 0u);
    EXPECT_GT(fused.counts.trianglesTriviallyRejected, 0u);
    EXPECT_GT(fused.counts.trianglesClipped, 0u);
    EXPECT_GT(fused.counts.trianglesClippedAway, 0u);
    EXPECT_GT(fused.counts.piecesBackFacing, 0u);
    EXPECT_GT(fused.counts.primitivesNonFinite, 0u);
    EXPECT_GT(fused.counts.screenTrianglesDrawn, 0u);
}

TEST(FusedFrontEnd, IndexBeyondTheVerticesThrowsAsTheStagesDo) {
    Scene s = cameraScene(64, 48);
    ObjectSpaceMesh mesh = makeCube();
    mesh.indices[4] = static_cast<std::uint32_t>(mesh.vertices.size());
    s.instances.push_back(instanceOf(mesh, translate(Vec3d{0, 0, -4}), false));
    EXPECT_THROW(recordFrontEnd(s, FrontEnd::Stepwise), std::out_of_range);
    EXPECT_THROW(recordFrontEnd(s, FrontEnd::Fused), std::out_of_range);
}
