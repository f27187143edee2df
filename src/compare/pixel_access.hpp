// Private to rasterpipe_compare: fast access to float pixels. ImageBuf::get_pixels and
// set_pixels convert pixel by pixel (about 130 ms for a 1024² RGB image); the images compared
// here are local, contiguous float buffers, so their memory is used directly.
// Not here: anything that changes pixel values.
#pragma once

#include <cstddef>
#include <vector>

#include <OpenImageIO/imagebuf.h>

namespace rasterpipe::compare::detail {

// Interleaved float pixels, row-major from the data window's origin: the image's own memory
// when it is a contiguous local float buffer (images from readImageForComparison and every
// picture made here), else a converted copy.
class FloatPixels {
public:
    explicit FloatPixels(const OIIO::ImageBuf& image) {
        const OIIO::ImageSpec& spec = image.spec();
        const auto channelBytes = static_cast<OIIO::stride_t>(sizeof(float));
        const bool contiguous = image.localpixels() != nullptr && spec.format == OIIO::TypeDesc::FLOAT &&
                                image.pixel_stride() == channelBytes * spec.nchannels &&
                                image.scanline_stride() == image.pixel_stride() * spec.width;
        if (contiguous) {
            data_ = static_cast<const float*>(image.localpixels());
        } else {
            copy_.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
            image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, copy_.data());
            data_ = copy_.data();
        }
    }
    const float* data() const { return data_; }

private:
    std::vector<float> copy_;
    const float* data_ = nullptr;
};

// A new local float image, zero-filled, and its writable memory (interleaved, row-major).
inline OIIO::ImageBuf makeFloatImage(int width, int height, int channels) {
    return OIIO::ImageBuf(OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::FLOAT));
}
inline float* writablePixels(OIIO::ImageBuf& image) { return static_cast<float*>(image.localpixels()); }

}  // namespace rasterpipe::compare::detail
