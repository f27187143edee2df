#include <rasterpipe/image/srgb_tables.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <vector>

#include <rasterpipe/image/srgb.hpp>

namespace rasterpipe {

namespace {

std::uint8_t encodeByFormula(float linear) { return quantizeUnorm8(encodeSrgb(linear)); }

// The floats of (0, 1] in buckets of 2^16 consecutive bit patterns (the exponent and the top
// 7 mantissa bits: 1/128 of an octave each). A bucket holds the byte at its first float and
// the float where the byte steps up by one inside it, if it does; a bucket with two steps
// (none has them: the steps lie at least 0.9 % apart above the linear toe, and the toe's
// codes 0–10 are far apart in relative terms) would be marked and left to the formula.
// Non-negative floats are ordered as their bit patterns, so bisection runs over integers.
constexpr int kBucketShift = 16;

struct EncodeBuckets {
    struct Bucket {
        float step = std::numeric_limits<float>::infinity();  // first float of the bucket at base + 1
        std::uint8_t base = 0;
        bool exact = true;
    };
    std::vector<Bucket> buckets;
    EncodeBuckets() {
        const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
        buckets.resize((one >> kBucketShift) + 1);
        for (std::uint32_t b = 0; b < buckets.size(); ++b) {
            const std::uint32_t first = b << kBucketShift;
            const std::uint32_t last = std::min(first | ((1u << kBucketShift) - 1), one);
            Bucket& bucket = buckets[b];
            bucket.base = encodeByFormula(std::bit_cast<float>(first));
            const std::uint8_t top = encodeByFormula(std::bit_cast<float>(last));
            if (top == bucket.base) continue;
            if (top != bucket.base + 1) {
                bucket.exact = false;
                continue;
            }
            std::uint32_t lo = first, hi = last;  // encode(lo) = base, encode(hi) = base + 1
            while (hi - lo > 1) {
                const std::uint32_t mid = lo + (hi - lo) / 2;
                (encodeByFormula(std::bit_cast<float>(mid)) == bucket.base ? lo : hi) = mid;
            }
            bucket.step = std::bit_cast<float>(hi);
        }
    }
};

struct DecodeTable {
    std::array<float, 256> inputs{};   // k / 255.0f
    std::array<float, 256> outputs{};  // float(decodeSrgb(inputs[k]))
    DecodeTable() {
        for (int k = 0; k < 256; ++k) {
            inputs[static_cast<std::size_t>(k)] = static_cast<float>(k) / 255.0f;
            outputs[static_cast<std::size_t>(k)] = static_cast<float>(decodeSrgb(inputs[static_cast<std::size_t>(k)]));
        }
    }
};

const EncodeBuckets& encodeBuckets() {
    static const EncodeBuckets table;  // thread-safe initialisation (C++11 [stmt.dcl])
    return table;
}

const DecodeTable& decodeTable() {
    static const DecodeTable table;
    return table;
}

}  // namespace

std::uint8_t encodeSrgb8(float linear) {
    // NaN, negatives (−0 included) and values above 1 take the formula: its clamps decide.
    if (!(linear > 0.0f && linear <= 1.0f)) return encodeByFormula(linear);
    const auto& bucket = encodeBuckets().buckets[std::bit_cast<std::uint32_t>(linear) >> kBucketShift];
    if (!bucket.exact) return encodeByFormula(linear);
    return static_cast<std::uint8_t>(bucket.base + (linear >= bucket.step ? 1 : 0));
}

float decodeSrgbTexel(float encoded) {
    const DecodeTable& table = decodeTable();
    if (encoded >= 0.0f && encoded <= 1.0f) {
        const auto k = static_cast<std::size_t>(std::lround(encoded * 255.0f));
        if (table.inputs[k] == encoded && std::signbit(encoded) == std::signbit(table.inputs[k])) return table.outputs[k];
    }
    return static_cast<float>(decodeSrgb(encoded));
}

}  // namespace rasterpipe
