#include <rasterpipe/oiio/oiio_image_writer.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/image/srgb.hpp>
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

// Writes `pixels` (of `pixelType`, spec.nchannels per pixel) in the format `path` names,
// atomically. OpenImageIO's writers do not report a failed write to their file (a full disk
// gives a truncated file and success). PNG and JPEG are encoded into memory and written by
// writeBytesToFile, which checks every write. Not every writer that claims "ioproxy" can use
// one (the TIFF writer produced a file without its ImageLength field), so the others write
// their file and it is read back whole.
void writeWithOiio(const std::filesystem::path& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc pixelType,
                   const void* pixels) {
    writeFileAtomically(path, [&](const std::filesystem::path& temporary) {
        auto out = OIIO::ImageOutput::create(temporary.string());
        if (!out) throw InputError(path.string(), "", "cannot write this image format: " + OIIO::geterror());
        const std::string format = out->format_name();
        if ((format == "png" || format == "jpeg") && out->supports("ioproxy")) {
            std::vector<unsigned char> bytes;
            OIIO::Filesystem::IOVecOutput memory(bytes);
            out->set_ioproxy(&memory);
            if (!out->open(temporary.string(), spec) || !out->write_image(pixelType, pixels) || !out->close()) {
                throw InputError(path.string(), "", "cannot write the image: " + out->geterror());
            }
            writeBytesToFile(temporary, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
            return;
        }
        if (!out->open(temporary.string(), spec) || !out->write_image(pixelType, pixels) || !out->close()) {
            throw InputError(path.string(), "", "cannot write the image: " + out->geterror());
        }
        auto in = OIIO::ImageInput::open(temporary.string());
        std::vector<float> check(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
        if (!in || !in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, check.data())) {
            throw InputError(path.string(), "", "cannot write the image: the file written does not read back whole (" +
                                                    (in ? in->geterror() : OIIO::geterror()) + ")");
        }
    });
}

OIIO::TypeDesc storedType(SampleFormat format) {
    switch (format) {
        case SampleFormat::Unorm8: return OIIO::TypeDesc::UINT8;
        case SampleFormat::Unorm16: return OIIO::TypeDesc::UINT16;
        case SampleFormat::Half: return OIIO::TypeDesc::HALF;
        case SampleFormat::Float: return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::UINT8;
}

}  // namespace

void writeSrgb8ImageWithOiio(const std::filesystem::path& path, const Srgb8Image& image) {
    writeWithOiio(path, specFor(image), OIIO::TypeDesc::UINT8, image.bytes.data());
}

void writeImageWithOiio(const std::filesystem::path& path, const LinearImage& image, const ImageEncoding& encoding) {
    const int channels = encoding.alpha ? 4 : 3;
    OIIO::ImageSpec spec(image.width, image.height, channels, storedType(encoding.format));
    spec.attribute("Software", "rasterpipe");
    std::vector<float> values(static_cast<std::size_t>(image.width) * image.height * channels);
    if (encoding.linear()) {
        spec.attribute("oiio:ColorSpace", "Linear");
        for (std::size_t i = 0; i < image.pixels.size(); ++i) {
            const Vec4f& p = image.pixels[i];
            // OpenEXR stores colour premultiplied by alpha; without alpha the colour as is.
            const float a = encoding.alpha ? p.w : 1.0f;
            for (int c = 0; c < 3; ++c) values[i * channels + c] = p[static_cast<std::size_t>(c)] * a;
            if (encoding.alpha) values[i * channels + 3] = p.w;
        }
    } else {
        spec.attribute("oiio:ColorSpace", "sRGB");
        spec.attribute("oiio:UnassociatedAlpha", 1);  // straight alpha, as PNG stores it
        for (std::size_t i = 0; i < image.pixels.size(); ++i) {
            const Vec4f& p = image.pixels[i];
            // OpenImageIO converts float to UINT16 as round(v · 65535) of the clamped value.
            for (int c = 0; c < 3; ++c)
                values[i * channels + c] = static_cast<float>(encodeSrgb(std::clamp(p[static_cast<std::size_t>(c)], 0.0f, 1.0f)));
            if (encoding.alpha) values[i * channels + 3] = std::clamp(p.w, 0.0f, 1.0f);
        }
    }
    writeWithOiio(path, spec, OIIO::TypeDesc::FLOAT, values.data());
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
