// Reading a fuzzer's byte string as typed values, for the fuzz targets of fuzz/.
//
// Implements: bytes, small integers and numbers chosen so that a few mutations reach every
// kind of double the stages must survive — NaN, ±Inf, ±the largest finite, the smallest
// normal and denormal, ±0, values near zero, raw bit patterns, and ordinary small
// coordinates — and the rest of the input as a string.
// Does not implement: anything libFuzzer-specific (the replay drivers of the g++ build use it
// too, so it cannot use clang's FuzzedDataProvider).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace rasterpipe::fuzz {

class FuzzBytes {
public:
    FuzzBytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    bool empty() const { return position_ >= size_; }
    std::size_t remaining() const { return empty() ? 0 : size_ - position_; }

    // The next byte, 0 once the input is used up (so every read is defined).
    std::uint8_t byte() { return empty() ? 0 : data_[position_++]; }

    // An integer in [0, count).
    unsigned choice(unsigned count) { return byte() % count; }

    // A double, its kind chosen by a tag byte: tag % 4 == 0 one of kSpecialValues, 1 the raw
    // bits of the next 8 bytes, 2 a 16-bit fixed-point value in ±128 (1/256 steps: where
    // coordinates usually are), 3 the raw bits of a float.
    double number() {
        std::uint8_t tag = byte();
        switch (tag % 4) {
            case 0: return kSpecialValues[(tag / 4) % kSpecialValueCount];
            case 1: return bitsAs<double, std::uint64_t>();
            case 2: return static_cast<std::int16_t>(bitsAs<std::int16_t, std::uint16_t>()) / 256.0;
            default: return static_cast<double>(bitsAs<float, std::uint32_t>());
        }
    }
    float floatNumber() { return static_cast<float>(number()); }

    // Everything not read yet.
    std::string rest() {
        std::string text(reinterpret_cast<const char*>(data_) + position_, remaining());
        position_ = size_;
        return text;
    }

private:
    static constexpr int kSpecialValueCount = 20;
    static constexpr double kSpecialValues[kSpecialValueCount] = {
        0.0, 1.0, -1.0, 0.5, -0.0,
        std::numeric_limits<double>::quiet_NaN(),
        std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(),
        std::numeric_limits<double>::max(),
        -std::numeric_limits<double>::max(),
        std::numeric_limits<double>::min(),            // smallest normal
        std::numeric_limits<double>::denorm_min(),     // smallest denormal
        -std::numeric_limits<double>::denorm_min(),
        1e-9, -1e-9,                                   // w near 0, both sides
        1e-300, 1e300, -1e300,
        static_cast<double>(std::numeric_limits<float>::max()),
        static_cast<double>(std::numeric_limits<float>::denorm_min()),
    };

    template <typename Value, typename Bits>
    Value bitsAs() {
        Bits bits = 0;
        for (std::size_t i = 0; i < sizeof bits; ++i) bits = static_cast<Bits>(bits | static_cast<Bits>(Bits{byte()} << (8 * i)));
        Value value;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }

    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t position_ = 0;
};

}  // namespace rasterpipe::fuzz
