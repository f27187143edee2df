#include <rasterpipe/raster/fragment_quad.hpp>

#include <algorithm>
#include <bit>

#include <rasterpipe/raster/batch_interpolation.hpp>

namespace rasterpipe {

namespace {

Vec2d pixelCentre(int x, int y) { return {x + 0.5, y + 0.5}; }

// The perspective-correct weights of the three vertices at screen position p: qᵢ = λᵢ/wᵢ,
// normalised to sum to 1 (Heckbert & Moreton 1991), with λ the attribute barycentrics of
// triangle_setup.hpp. interpolateVaryings computes exactly this.
void perspectiveWeightsAt(const TriangleSetup& setup, Vec2d p, double q[3]) {
    Vec3d lambda = attributeBarycentricsAt(setup, p);
    q[0] = lambda.x * setup.vertices[0].inverseW;
    q[1] = lambda.y * setup.vertices[1].inverseW;
    q[2] = lambda.z * setup.vertices[2].inverseW;
    double inverse = 1.0 / (q[0] + q[1] + q[2]);
    q[0] *= inverse;
    q[1] *= inverse;
    q[2] *= inverse;
}

// Slot `slot` at the point of weights q, rounded to float as interpolateVaryings does.
float blendSlot(const TriangleSetup& setup, const double q[3], int slot) {
    return static_cast<float>(q[0] * setup.vertices[0].varyings.values[static_cast<std::size_t>(slot)] +
                              q[1] * setup.vertices[1].varyings.values[static_cast<std::size_t>(slot)] +
                              q[2] * setup.vertices[2].varyings.values[static_cast<std::size_t>(slot)]);
}

struct TexcoordSet {
    VaryingSlot u, v;
    TexcoordDerivative dudx, dvdx, dudy, dvdy;
};
constexpr TexcoordSet kTexcoordSets[2] = {
    {kVaryingTexcoordU, kVaryingTexcoordV, kTexcoord0DuDx, kTexcoord0DvDx, kTexcoord0DuDy, kTexcoord0DvDy},
    {kVaryingTexcoord1U, kVaryingTexcoord1V, kTexcoord1DuDx, kTexcoord1DvDx, kTexcoord1DuDy, kTexcoord1DvDy},
};

bool hasSet(VaryingMask mask, const TexcoordSet& set) {
    return (mask & varyingBit(set.u)) && (mask & varyingBit(set.v));
}

// Texture derivatives of quad `quad`. PerQuad and Llvmpipe: one pair for the whole quad, the
// coarse differences from lane 0 to its right neighbour (lane 1) and to the row above (lane
// 2, negated: the derivative is per row down the image), as GLSL's dFdxCoarse/dFdyCoarse and
// llvmpipe take them. PerPixel: each pixel's forward differences to the next pixel centre to
// the right and below, wherever those are.
void setTexcoordDerivatives(FragmentBatch& batch, const TriangleSetup& setup, int quad) {
    const int first = quad * kQuadLanes;
    auto& d = batch.texcoordDerivatives;
    for (const TexcoordSet& set : kTexcoordSets) {
        if (!hasSet(batch.varyingMask, set)) continue;
        const float* u = batch.varyings[set.u];
        const float* v = batch.varyings[set.v];
        if (batch.textureLod != TextureLodRule::PerPixel) {
            float dudx = u[first + 1] - u[first], dvdx = v[first + 1] - v[first];
            float dudy = (u[first + 2] - u[first]) * -1.0f, dvdy = (v[first + 2] - v[first]) * -1.0f;
            for (int lane = first; lane < first + kQuadLanes; ++lane) {
                d[set.dudx][lane] = dudx;
                d[set.dvdx][lane] = dvdx;
                d[set.dudy][lane] = dudy;
                d[set.dvdy][lane] = dvdy;
            }
            continue;
        }
        for (int lane = first; lane < first + kQuadLanes; ++lane) {
            int x = batch.laneX(lane), y = batch.laneY(lane);
            double right[3], below[3];
            perspectiveWeightsAt(setup, pixelCentre(x + 1, y), right);
            perspectiveWeightsAt(setup, pixelCentre(x, y + 1), below);
            d[set.dudx][lane] = blendSlot(setup, right, set.u) - u[lane];
            d[set.dvdx][lane] = blendSlot(setup, right, set.v) - v[lane];
            d[set.dudy][lane] = blendSlot(setup, below, set.u) - u[lane];
            d[set.dvdy][lane] = blendSlot(setup, below, set.v) - v[lane];
        }
    }
}

// Every lane's varyings one by one, for a triangle whose attribute planes are not valid
// (degenerate before snapping, not after): attributeBarycentricsAt falls back to the snapped
// barycentrics, per pixel.
void interpolateLanesOneByOne(FragmentBatch& batch, const TriangleSetup& setup) {
    for (int lane = 0; lane < batch.laneCount(); ++lane) {
        double q[3];
        perspectiveWeightsAt(setup, pixelCentre(batch.laneX(lane), batch.laneY(lane)), q);
        for (VaryingMask m = batch.varyingMask; m != 0; m &= m - 1) {
            const int slot = std::countr_zero(m);
            batch.varyings[slot][lane] = blendSlot(setup, q, slot);
        }
    }
}

}  // namespace

QuadPosition quadOfPixel(int x, int y, int framebufferHeight) {
    int glRow = framebufferHeight - 1 - y;
    QuadPosition q;
    q.x = x & ~1;
    q.y = framebufferHeight - 1 - (glRow & ~1);
    q.lane = (x - q.x) + 2 * (q.y - y);
    return q;
}

void beginFragmentBatch(FragmentBatch& batch, const ScreenTriangle& triangle, TextureLodRule rule,
                        VaryingMask varyings) {
    batch.quadCount = 0;
    batch.liveMask = 0;
    batch.varyingMask = varyings;
    batch.textureLod = rule;
    batch.frontFacing = triangle.frontFacing;
    batch.faceNormal = triangle.faceNormal;
    batch.triangle = &triangle;
}

void appendFragmentQuad(FragmentBatch& batch, int quadX, int quadY, std::uint32_t liveLanes) {
    const int quad = batch.quadCount++;
    batch.quadX[static_cast<std::size_t>(quad)] = quadX;
    batch.quadY[static_cast<std::size_t>(quad)] = quadY;
    batch.liveMask |= (liveLanes & 0xfu) << (quad * kQuadLanes);
}

void interpolateFragmentBatch(FragmentBatch& batch, const TriangleSetup& setup) {
    if (setup.attributePlanesValid) interpolateBatchVaryings(batch, setup);
    else interpolateLanesOneByOne(batch, setup);
    for (int quad = 0; quad < batch.quadCount; ++quad) setTexcoordDerivatives(batch, setup, quad);
}

void setSingleFragment(FragmentBatch& batch, int x, int y, const Varyings& varyings, Vec3f faceNormal,
                       TextureLodRule rule) {
    batch.quadCount = 1;
    batch.quadX[0] = x;
    batch.quadY[0] = y;
    batch.liveMask = 1;
    batch.varyingMask = kAllVaryings;
    batch.textureLod = rule;
    batch.frontFacing = true;
    batch.faceNormal = faceNormal;
    batch.triangle = nullptr;
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        for (int slot = 0; slot < kVaryingCount; ++slot)
            batch.varyings[slot][lane] = varyings.values[static_cast<std::size_t>(slot)];
        for (int d = 0; d < kTexcoordDerivativeCount; ++d) batch.texcoordDerivatives[d][lane] = 0.0f;
    }
}

namespace {

// The batch of pixel (x, y) alone, every varying slot interpolated; returns its lane.
int singlePixelBatch(FragmentBatch& batch, const TriangleSetup& setup, const ScreenTriangle& triangle, int x, int y,
                     TextureLodRule rule, int framebufferHeight) {
    QuadPosition quad = quadOfPixel(x, y, framebufferHeight);
    beginFragmentBatch(batch, triangle, rule, kAllVaryings);
    appendFragmentQuad(batch, quad.x, quad.y, 1u << quad.lane);
    interpolateFragmentBatch(batch, setup);
    return quad.lane;
}

}  // namespace

FragmentInput fragmentInputAt(const TriangleSetup& setup, const ScreenTriangle& triangle, int x, int y,
                              TextureLodRule rule, int framebufferHeight) {
    FragmentBatch batch;
    int lane = singlePixelBatch(batch, setup, triangle, x, y, rule, framebufferHeight);
    return batch.laneInput(lane);
}

FragmentOutput shadeFragment(const FragmentShader& shader, const TriangleSetup& setup, const ScreenTriangle& triangle,
                             int x, int y, TextureLodRule rule, int framebufferHeight, FragmentInput* input) {
    FragmentBatch batch;
    int lane = singlePixelBatch(batch, setup, triangle, x, y, rule, framebufferHeight);
    if (input) *input = batch.laneInput(lane);
    FragmentBatchOutput out;
    out.discardMask = 0;
    shader.shade(batch, out);
    return out.laneOutput(lane);
}

}  // namespace rasterpipe
