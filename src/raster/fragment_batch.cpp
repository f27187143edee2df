#include <rasterpipe/raster/fragment_batch.hpp>

namespace rasterpipe {

FragmentInput FragmentBatch::laneInput(int lane) const {
    FragmentInput input;
    input.x = laneX(lane);
    input.y = laneY(lane);
    for (int slot = 0; slot < kVaryingCount; ++slot)
        input.varyings.values[static_cast<std::size_t>(slot)] = (varyingMask >> slot) & 1u ? varyings[slot][lane] : 0.0f;
    const auto& d = texcoordDerivatives;
    input.texcoordDx = {d[kTexcoord0DuDx][lane], d[kTexcoord0DvDx][lane]};
    input.texcoordDy = {d[kTexcoord0DuDy][lane], d[kTexcoord0DvDy][lane]};
    input.texcoord1Dx = {d[kTexcoord1DuDx][lane], d[kTexcoord1DvDx][lane]};
    input.texcoord1Dy = {d[kTexcoord1DuDy][lane], d[kTexcoord1DvDy][lane]};
    input.textureLod = textureLod;
    input.frontFacing = frontFacing;
    input.faceNormal = faceNormal;
    return input;
}

}  // namespace rasterpipe
