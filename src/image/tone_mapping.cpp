#include <rasterpipe/image/tone_mapping.hpp>

#include <algorithm>
#include <cmath>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/parallel/parallel_for.hpp>

namespace rasterpipe {

namespace {

// Khronos PBR Neutral, exactly as the Khronos reference GLSL writes it.
Vec3f pbrNeutral(Vec3f color) {
    constexpr float kStartCompression = 0.8f - 0.04f;
    constexpr float kDesaturation = 0.15f;
    float x = std::min(color.x, std::min(color.y, color.z));
    float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
    color -= Vec3f{1, 1, 1} * offset;
    float peak = std::max(color.x, std::max(color.y, color.z));
    if (peak < kStartCompression) return color;
    constexpr float d = 1 - kStartCompression;
    float newPeak = 1 - d * d / (peak + d - kStartCompression);
    color *= newPeak / peak;
    float g = 1 - 1 / (kDesaturation * (peak - newPeak) + 1);
    return color * (1 - g) + Vec3f{1, 1, 1} * (newPeak * g);
}

// Stephen Hill's ACES fit (BakingLab ACES.hlsl), matrices row by row.
const Mat3f kAcesInput = Mat3f::fromRows({0.59719f, 0.35458f, 0.04823f}, {0.07600f, 0.90834f, 0.01566f},
                                         {0.02840f, 0.13383f, 0.83777f});
const Mat3f kAcesOutput = Mat3f::fromRows({1.60475f, -0.53108f, -0.07367f}, {-0.10208f, 1.10813f, -0.00605f},
                                          {-0.00327f, -0.07276f, 1.07602f});

float rrtAndOdtFit(float v) {
    float a = v * (v + 0.0245786f) - 0.000090537f;
    float b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
    return a / b;
}

Vec3f acesHill(Vec3f color) {
    Vec3f v = kAcesInput * color;
    v = {rrtAndOdtFit(v.x), rrtAndOdtFit(v.y), rrtAndOdtFit(v.z)};
    v = kAcesOutput * v;
    return {std::clamp(v.x, 0.0f, 1.0f), std::clamp(v.y, 0.0f, 1.0f), std::clamp(v.z, 0.0f, 1.0f)};
}

// Minimal AgX (Wrensch), matrices row by row (the GLSL's column-major mat3 transposed).
const Mat3f kAgxInset = Mat3f::fromRows({0.842479062253094f, 0.0784335999999992f, 0.0792237451477643f},
                                        {0.0423282422610123f, 0.878468636469772f, 0.0791661274605434f},
                                        {0.0423756549057051f, 0.0784336f, 0.879142973793104f});
const Mat3f kAgxOutset = Mat3f::fromRows({1.19687900512017f, -0.0980208811401368f, -0.0990297440797205f},
                                         {-0.0528968517574562f, 1.15190312990417f, -0.0989611768448433f},
                                         {-0.0529716355144438f, -0.0980434501171241f, 1.15107367264116f});
constexpr float kAgxMinEv = -12.47393f, kAgxMaxEv = 4.026069f;
constexpr float kAgxDisplayGamma = 2.2f;

float agxContrast(float x) {
    float x2 = x * x, x4 = x2 * x2;
    return 15.5f * x4 * x2 - 40.14f * x4 * x + 31.96f * x4 - 6.868f * x2 * x + 0.4298f * x2 + 0.1191f * x - 0.00232f;
}

Vec3f agx(Vec3f color) {
    Vec3f v = kAgxInset * color;
    auto curve = [](float c) {
        float ev = std::clamp(std::log2(std::max(c, 1e-10f)), kAgxMinEv, kAgxMaxEv);
        return agxContrast((ev - kAgxMinEv) / (kAgxMaxEv - kAgxMinEv));
    };
    v = kAgxOutset * Vec3f{curve(v.x), curve(v.y), curve(v.z)};
    auto linearise = [](float c) { return std::pow(std::max(c, 0.0f), kAgxDisplayGamma); };
    return {linearise(v.x), linearise(v.y), linearise(v.z)};
}

}  // namespace

const char* toneMapperName(ToneMapper mapper) {
    switch (mapper) {
        case ToneMapper::None: return "none";
        case ToneMapper::PbrNeutral: return "pbr-neutral";
        case ToneMapper::Aces: return "aces";
        case ToneMapper::Agx: return "agx";
    }
    return "?";
}

Vec3f toneMap(Vec3f linear, ToneMapper mapper) {
    switch (mapper) {
        case ToneMapper::None: return linear;
        case ToneMapper::PbrNeutral: return pbrNeutral(linear);
        case ToneMapper::Aces: return acesHill(linear);
        case ToneMapper::Agx: return agx(linear);
    }
    return linear;
}

void toneMapColors(Vec4f* colors, std::size_t count, ToneMapper mapper, double exposureEv) {
    if (mapper == ToneMapper::None && exposureEv == 0) return;  // the identity, bit for bit
    const float scale = static_cast<float>(std::exp2(exposureEv));
    for (std::size_t i = 0; i < count; ++i) {
        Vec3f c = toneMap(colors[i].xyz() * scale, mapper);
        colors[i] = {c.x, c.y, c.z, colors[i].w};
    }
}

void toneMapImage(LinearImage& image, ToneMapper mapper, double exposureEv) {
    if (mapper == ToneMapper::None && exposureEv == 0) return;  // the identity, bit for bit
    parallelForRange(static_cast<std::size_t>(image.height), 16, [&](std::size_t begin, std::size_t end) {
        for (std::size_t y = begin; y < end; ++y)
            toneMapColors(&image.pixels[y * static_cast<std::size_t>(image.width)], static_cast<std::size_t>(image.width),
                          mapper, exposureEv);
    });
}

}  // namespace rasterpipe
