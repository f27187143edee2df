#include <rasterpipe/oiio/oiio_image_writer.hpp>

#include <OpenImageIO/imageio.h>

#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

void writeSrgb8ImageWithOiio(const std::filesystem::path& path, const Srgb8Image& image) {
    writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
        auto out = OIIO::ImageOutput::create(temporary.string());
        if (!out) throw InputError(path.string(), "", "cannot write this image format: " + OIIO::geterror());
        OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
        spec.attribute("oiio:ColorSpace", "sRGB");
        // Our pixels have straight alpha, which is what PNG stores. Without this OpenImageIO
        // takes them for premultiplied and divides colour by alpha on the way out.
        spec.attribute("oiio:UnassociatedAlpha", 1);
        spec.attribute("Software", "rasterpipe");
        if (!out->open(temporary.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.bytes.data()) ||
            !out->close()) {
            throw InputError(path.string(), "", "cannot write the image: " + out->geterror());
        }
    });
}

}  // namespace rasterpipe
