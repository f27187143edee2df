#include <rasterpipe/oiio/oiio_image_writer.hpp>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

namespace {

OIIO::ImageSpec specFor(const Srgb8Image& image) {
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    // Our pixels have straight alpha, which is what PNG stores. Without this OpenImageIO
    // takes them for premultiplied and divides colour by alpha on the way out.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    spec.attribute("Software", "rasterpipe");
    return spec;
}

}  // namespace

void writeSrgb8ImageWithOiio(const std::filesystem::path& path, const Srgb8Image& image) {
    writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
        auto out = OIIO::ImageOutput::create(temporary.string());
        if (!out) throw InputError(path.string(), "", "cannot write this image format: " + OIIO::geterror());
        const OIIO::ImageSpec spec = specFor(image);
        // OpenImageIO's writers do not report a failed write to their file (a full disk gives
        // a truncated file and success). PNG and JPEG are encoded into memory and written by
        // writeBytesToFile, which checks every write. Not every writer that claims "ioproxy"
        // can use one (the TIFF writer produced a file without its ImageLength field), so the
        // others write their file and it is read back whole.
        const std::string format = out->format_name();
        if ((format == "png" || format == "jpeg") && out->supports("ioproxy")) {
            std::vector<unsigned char> bytes;
            OIIO::Filesystem::IOVecOutput memory(bytes);
            out->set_ioproxy(&memory);
            if (!out->open(temporary.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.bytes.data()) ||
                !out->close()) {
                throw InputError(path.string(), "", "cannot write the image: " + out->geterror());
            }
            writeBytesToFile(temporary, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
            return;
        }
        // The others write the file themselves; it is read back whole, so that a truncated
        // file is an error rather than renamed into place.
        if (!out->open(temporary.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.bytes.data()) ||
            !out->close()) {
            throw InputError(path.string(), "", "cannot write the image: " + out->geterror());
        }
        auto in = OIIO::ImageInput::open(temporary.string());
        std::vector<unsigned char> check(image.bytes.size());
        if (!in || !in->read_image(0, 0, 0, image.channels, OIIO::TypeDesc::UINT8, check.data())) {
            throw InputError(path.string(), "", "cannot write the image: the file written does not read back whole (" +
                                                    (in ? in->geterror() : OIIO::geterror()) + ")");
        }
    });
}

void writeSrgb8AnimationWithOiio(const std::filesystem::path& path, const std::vector<Srgb8Image>& frames,
                                 double framesPerSecond) {
    if (frames.empty()) throw InputError(path.string(), "", "no frames to write");
    for (const Srgb8Image& frame : frames) {
        if (frame.width != frames[0].width || frame.height != frames[0].height || frame.channels != frames[0].channels) {
            throw InputError(path.string(), "", "every frame of an animation must have the same size");
        }
    }
    writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
        auto out = OIIO::ImageOutput::create(temporary.string());
        if (!out) throw InputError(path.string(), "", "cannot write this image format: " + OIIO::geterror());
        if (!out->supports("multiimage")) throw InputError(path.string(), "", "this format cannot hold several frames: use .gif");
        OIIO::ImageSpec spec(frames[0].width, frames[0].height, frames[0].channels, OIIO::TypeDesc::UINT8);
        spec.attribute("oiio:ColorSpace", "sRGB");
        spec.attribute("oiio:UnassociatedAlpha", 1);
        spec.attribute("Software", "rasterpipe");
        // OpenImageIO's GIF writer reads the frame rate as a rational; hundredths of a frame
        // per second keep fractional rates such as 29.97.
        int rate[2] = {static_cast<int>(std::lround(framesPerSecond * 100)), 100};
        spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
        spec.attribute("oiio:LoopCount", 0);  // loop forever
        std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
        if (!out->open(temporary.string(), static_cast<int>(specs.size()), specs.data())) {
            throw InputError(path.string(), "", "cannot write the animation: " + out->geterror());
        }
        for (std::size_t i = 0; i < frames.size(); ++i) {
            if ((i > 0 && !out->open(temporary.string(), specs[i], OIIO::ImageOutput::AppendSubimage)) ||
                !out->write_image(OIIO::TypeDesc::UINT8, frames[i].bytes.data())) {
                throw InputError(path.string(), "", "cannot write frame " + std::to_string(i) + ": " + out->geterror());
            }
        }
        if (!out->close()) throw InputError(path.string(), "", "cannot write the animation: " + out->geterror());
    });
}

}  // namespace rasterpipe
