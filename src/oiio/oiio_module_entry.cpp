// The implementation of OiioModule (oiio/oiio_module.hpp) and the module's one exported
// function. Built twice over the same object: into librasterpipe_oiio.so, which the
// `rasterpipe` executable loads, and into programs that link OpenImageIO anyway (tests,
// benchmarks), where oiio_module_loader.cpp finds the function without dlopen.
#include <rasterpipe/compare/compare_request.hpp>
#include <rasterpipe/io/interrupt.hpp>
#include <rasterpipe/oiio/oiio_image_decoder.hpp>
#include <rasterpipe/oiio/oiio_image_writer.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>

namespace rasterpipe {

namespace {

class OiioModuleImplementation final : public OiioModule {
public:
    const char* rasterpipeVersion() const override { return RASTERPIPE_VERSION; }
    int interfaceVersion() const override { return kOiioModuleInterfaceVersion; }

    void writeSrgb8Image(const std::filesystem::path& path, const Srgb8Image& image) const override {
        writeSrgb8ImageWithOiio(path, image);
    }

    void writeImage(const std::filesystem::path& path, const LinearImage& image,
                    const ImageEncoding& encoding) const override {
        writeImageWithOiio(path, image, encoding);
    }

    void writeSrgb8Animation(const std::filesystem::path& path, const std::vector<Srgb8Image>& frames,
                             double framesPerSecond) const override {
        writeSrgb8AnimationWithOiio(path, frames, framesPerSecond);
    }

    DecodedImage decodeImageBytes(const unsigned char* bytes, std::size_t size) const override {
        return decodeImageBytesWithOiio(bytes, size);
    }

    DecodedImage readLinearImageFile(const std::filesystem::path& path) const override {
        return readLinearImageFileWithOiio(path);
    }

    compare::CompareOutcome runComparison(const compare::CompareRequest& request) const override {
        return compare::runComparison(request);
    }
};

}  // namespace

}  // namespace rasterpipe

// Its name is kOiioModuleEntryPoint; oiio_module.map exports it and nothing else.
extern "C" [[gnu::visibility("default")]] const rasterpipe::OiioModule* rasterpipe_oiio_module_v3() {
    static const rasterpipe::OiioModuleImplementation module;
    // The module writes its outputs (compare's pictures, non-PNG images) with its own copy of
    // writeFileAtomically and its registry of temporary files: chain its interrupt handler
    // in front of the executable's, so that an interrupt removes those files too.
    rasterpipe::joinInstalledInterruptHandlers();
    return &module;
}
