#include <rasterpipe/compare/image_output.hpp>

#include <memory>
#include <stdexcept>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::compare {

void writePngAtomically(const std::filesystem::path& path, const OIIO::ImageBuf& image) {
    // Encoded in memory and written by writeBytesToFile: OpenImageIO's PNG writer ignores a
    // failed write (a full disk gave a truncated file it reported as written).
    writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
        std::string bytes;
        try {
            bytes = encodePng(image);
        } catch (const std::runtime_error& error) {
            throw InputError(path.string(), "", std::string("cannot write the image: ") + error.what());
        }
        writeBytesToFile(temporary, bytes, path);
    });
}

std::string encodePng(const OIIO::ImageBuf& image) {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
    if (!out) throw std::runtime_error("OpenImageIO has no PNG writer: " + OIIO::geterror());
    const OIIO::ImageSpec& in = image.spec();
    OIIO::ImageSpec spec(in.width, in.height, in.nchannels, OIIO::TypeDesc::UINT8);
    spec.channelnames = in.channelnames;
    spec.alpha_channel = in.alpha_channel;
    std::vector<float> pixels(static_cast<std::size_t>(in.width) * in.height * in.nchannels);
    image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, pixels.data());
    out->set_ioproxy(&memory);
    if (!out->open("memory.png", spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data())) {
        throw std::runtime_error("cannot encode a PNG in memory: " + out->geterror());
    }
    out->close();
    return std::string(bytes.begin(), bytes.end());
}

}  // namespace rasterpipe::compare
