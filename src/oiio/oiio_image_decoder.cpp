#include <rasterpipe/oiio/oiio_image_decoder.hpp>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <rasterpipe/image/srgb.hpp>
#include <rasterpipe/raster/fixed_point.hpp>

namespace rasterpipe {

namespace {

// Texels are stored as four floats: 2^25 of them (a 5792² image) take 512 MiB plus mips.
constexpr std::size_t kMaxTextureTexels = std::size_t{1} << 25;

// OpenImageIO picks its reader by the file name's extension; the bytes' signature decides.
const char* formatNameFor(const unsigned char* bytes, std::size_t size) {
    if (size >= 8 && std::memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) == 0) return "memory.png";
    if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) return "memory.jpg";
    if (size >= 2 && bytes[0] == 'B' && bytes[1] == 'M') return "memory.bmp";
    if (size >= 6 && (std::memcmp(bytes, "GIF87a", 6) == 0 || std::memcmp(bytes, "GIF89a", 6) == 0)) return "memory.gif";
    if (size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0) return "memory.webp";
    return nullptr;
}

}  // namespace

TextureLevel decodeImageBytesWithOiio(const unsigned char* bytes, std::size_t size, bool srgb) {
    const char* name = formatNameFor(bytes, size);
    if (!name) throw std::runtime_error("not a PNG, JPEG, BMP, GIF or WebP image");
    OIIO::Filesystem::IOMemReader memory(bytes, size);
    OIIO::ImageSpec config;
    // PNG stores straight alpha, and so does glTF: keep it unassociated.
    config.attribute("oiio:UnassociatedAlpha", 1);
    // With a config, OpenImageIO 2.4 takes the proxy from the config, not from the argument.
    void* proxy = &memory;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto input = OIIO::ImageInput::open(name, &config, &memory);
    if (!input) throw std::runtime_error("cannot decode the image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width < 1 || spec.height < 1 || spec.width > kMaxImageDimension || spec.height > kMaxImageDimension ||
        spec.nchannels < 1 || spec.nchannels > 4) {
        throw std::runtime_error("unsupported image size or channel count (" + std::to_string(spec.width) + "x" +
                                 std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) + " channels)");
    }
    if (static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) > kMaxTextureTexels) {
        throw std::runtime_error("the image is absurdly large (" + std::to_string(spec.width) + "x" +
                                 std::to_string(spec.height) + " texels, more than " + std::to_string(kMaxTextureTexels) + ")");
    }
    const int channels = spec.nchannels;
    std::vector<float> raw(static_cast<std::size_t>(spec.width) * spec.height * channels);
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, raw.data())) {
        throw std::runtime_error("cannot decode the image: " + input->geterror());
    }
    input->close();
    TextureLevel level;
    level.width = spec.width;
    level.height = spec.height;
    level.texels.resize(static_cast<std::size_t>(spec.width) * spec.height);
    auto decode = [srgb](float v) { return srgb ? static_cast<float>(decodeSrgb(v)) : v; };
    for (std::size_t i = 0; i < level.texels.size(); ++i) {
        const float* p = &raw[i * channels];
        Vec4f t;
        switch (channels) {
            case 1: t = {decode(p[0]), decode(p[0]), decode(p[0]), 1}; break;  // grey
            case 2: t = {decode(p[0]), decode(p[0]), decode(p[0]), p[1]}; break;  // grey + alpha
            case 3: t = {decode(p[0]), decode(p[1]), decode(p[2]), 1}; break;
            default: t = {decode(p[0]), decode(p[1]), decode(p[2]), p[3]}; break;
        }
        level.texels[i] = t;
    }
    return level;
}

}  // namespace rasterpipe
