// Gouraud shading: the Blinn-Phong light sums at the drawn triangle's three vertices,
// interpolated to each fragment (classic_shaders.hpp).
//
// The batch interface shades fragments, so the "vertex stage" runs here, once per batch (a
// batch holds fragments of one triangle): the sums at each vertex of batch.triangle, with the
// vertex's own normal and eye position, then blended with perspective-correct weights. The
// vertices are those the rasterizer draws: where the clipper cut a triangle, the new vertices
// carry normals interpolated along the cut edge, so lighting is evaluated there too (OpenGL
// lights before clipping and interpolates the lit colours at the cut; the two differ where a
// highlight lies inside the cut part). Lines and points have no triangle: they are lit per
// fragment with the interpolated normal.
#include "base_color.hpp"
#include "classic_shaders.hpp"
#include "triangle_barycentrics.hpp"

namespace rasterpipe {

namespace {

// The unit lighting normal of a vertex (or fragment) normal `n`: the face normal when the
// mesh has none, flipped on back faces (glTF 2.0 §3.9.5).
Vec3f lightingNormal(Vec3f n, const FragmentBatch& batch) {
    n = lengthSquared(n) > 1e-12f ? normalize(n) : batch.faceNormal;
    return batch.frontFacing ? n : -n;
}

}  // namespace

VaryingMask GouraudShader::varyingsRead() const {
    // Normals and positions only for lines and points; triangles read their vertices.
    return materialVaryingsRead(material_) | kNormalVaryings | kEyePositionVaryings;
}

void GouraudShader::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    const float shininess = classicShininess(material_);
    ClassicLightSums atVertex[3];
    if (batch.triangle) {
        for (int i = 0; i < 3; ++i) {
            const Varyings& v = batch.triangle->vertices[static_cast<std::size_t>(i)].varyings;
            atVertex[i] = classicLightSums(lighting_, lightingNormal(v.normal(), batch), v.eyePosition(), shininess);
        }
    }
    shadeLitLanes(material_, batch, out, [&](int lane, Vec4f base) {
        const FragmentInput input = batch.laneInput(lane);
        ClassicLightSums sums;
        if (batch.triangle) {
            const Vec3d q = perspectiveWeightsAt(*batch.triangle, batch.laneX(lane), batch.laneY(lane));
            for (int i = 0; i < 3; ++i) {
                const float w = static_cast<float>(q[static_cast<std::size_t>(i)]);
                sums.diffuse += atVertex[i].diffuse * w;
                sums.specular += atVertex[i].specular * w;
            }
        } else {
            sums = classicLightSums(lighting_, lightingNormal(input.varyings.normal(), batch), input.varyings.eyePosition(),
                                    shininess);
        }
        return Vec4f{classicRadiance(material_, base.xyz(), sums) + materialEmission(material_, input),
                     alphaModeOutput(material_, base.w)};
    });
}

}  // namespace rasterpipe
