#include <rasterpipe/oiio/oiio_image_decoder.hpp>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <rasterpipe/io/input_error.hpp>


namespace rasterpipe {

namespace {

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

DecodedImage decodeImageBytesWithOiio(const unsigned char* bytes, std::size_t size) {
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
    checkDecodableImage(spec.width, spec.height, spec.nchannels);
    DecodedImage image{spec.width, spec.height, spec.nchannels, {}};
    image.values.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.values.data())) {
        throw std::runtime_error("cannot decode the image: " + input->geterror());
    }
    input->close();
    return image;
}

DecodedImage readLinearImageFileWithOiio(const std::filesystem::path& path) {
    const std::string file = path.string();
    auto input = OIIO::ImageInput::open(file);
    if (!input) throw InputError(file, "", "cannot read the image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    try {
        checkDecodableImage(spec.width, spec.height, std::min(spec.nchannels, 4));
    } catch (const std::runtime_error& error) {
        throw InputError(file, "", error.what());
    }
    std::vector<float> all(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
    if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) {
        throw InputError(file, "", "cannot decode the image: " + input->geterror());
    }
    input->close();
    DecodedImage image{spec.width, spec.height, 3, {}};
    image.values.resize(static_cast<std::size_t>(spec.width) * spec.height * 3);
    for (std::size_t i = 0; i < static_cast<std::size_t>(spec.width) * spec.height; ++i)
        for (int c = 0; c < 3; ++c) image.values[i * 3 + c] = all[i * spec.nchannels + std::min(c, spec.nchannels - 1)];
    return image;
}

}  // namespace rasterpipe
