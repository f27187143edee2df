// The OpenImageIO module: every part of rasterpipe that needs OpenImageIO, behind one small
// interface, in a shared module (librasterpipe_oiio.so) that the `rasterpipe` executable
// loads with dlopen(3) the first time it needs it.
//
// Why: Debian 12's OpenImageIO pulls in OpenCV, GDAL, DCMTK, FFmpeg, OpenVDB, HDF5 … — ~250 shared
// libraries whose mapping, relocation and symbol lookup cost ~0.5 s before main() in every
// process that links it (docs/performance.md, "Start-up"). Most commands never touch an
// image file through it: `--version`, `orient`, `render` to a PNG (written by libpng,
// image/png_writer.hpp) even with PNG textures (decoded by libpng, image/png_reader.hpp).
// Only `compare`, decoding a texture that is not a PNG (JPEG, BMP, GIF, WebP) and writing an
// image in another format than PNG load the module.
//
// Where it is looked for (oiio_module_loader.cpp): first code linked into the program itself
// (the unit tests link it directly), then next to the running executable (the build tree:
// build/…/src/cli/), then in the install tree's lib/rasterpipe/ relative to the executable.
//
// Not here: the implementations (oiio_module_entry.cpp and the files it calls), the PNG path
// that does not need OpenImageIO.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <rasterpipe/compare/compare_request.hpp>
#include <rasterpipe/image/decoded_image.hpp>
#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/image/image_encoding.hpp>

namespace rasterpipe {

// Bumped whenever OiioModule changes, so that a module of another build is refused rather
// than called through a different virtual table. Part of the entry point's name too.
inline constexpr int kOiioModuleInterfaceVersion = 3;
inline constexpr const char* kOiioModuleFileName = "librasterpipe_oiio.so";
// The module's one exported function; it returns the module's single OiioModule.
inline constexpr const char* kOiioModuleEntryPoint = "rasterpipe_oiio_module_v3";

class OiioModule {
public:
    virtual ~OiioModule() = default;

    // The rasterpipe version and interface version the module was built with; the loader
    // refuses a module whose pair differs from the program's.
    virtual const char* rasterpipeVersion() const = 0;
    virtual int interfaceVersion() const = 0;

    // Writes 8-bit sRGB pixels in the format the extension names (writeFileAtomically).
    // Throws InputError naming the file when the format is unknown or the write fails.
    virtual void writeSrgb8Image(const std::filesystem::path& path, const Srgb8Image& image) const = 0;
    // Writes a display-linear image (after tone mapping) in `encoding` (image_encoding.hpp):
    // 16-bit sRGB-encoded (PNG, TIFF) or linear half/float OpenEXR (writeFileAtomically).
    // Throws InputError naming the file when the format cannot hold it or the write fails.
    virtual void writeImage(const std::filesystem::path& path, const LinearImage& image,
                            const ImageEncoding& encoding) const = 0;
    // Writes the frames as one animated image (GIF) at `framesPerSecond`, looping forever
    // (writeFileAtomically). Throws InputError naming the file when the format cannot hold
    // several frames or the write fails.
    virtual void writeSrgb8Animation(const std::filesystem::path& path, const std::vector<Srgb8Image>& frames,
                                     double framesPerSecond) const = 0;

    // Decodes PNG/JPEG/BMP/GIF/WebP bytes into channel values as stored
    // (oiio/oiio_image_decoder.hpp). Throws std::runtime_error saying why it cannot.
    virtual DecodedImage decodeImageBytes(const unsigned char* bytes, std::size_t size) const = 0;

    // Reads a linear-light image file (Radiance .hdr, OpenEXR .exr: an --environment) into
    // RGB floats as stored. Throws InputError naming the file when it cannot.
    virtual DecodedImage readLinearImageFile(const std::filesystem::path& path) const = 0;

    // `rasterpipe compare` once its command line is parsed (compare/compare_request.hpp):
    // prints its report on standard output. Throws InputError for trouble with one image pair.
    virtual compare::CompareOutcome runComparison(const compare::CompareRequest& request) const = 0;
};

// The module could not be found or loaded, or belongs to another build. The CLI prints the
// message and exits with kExitMissingModule (src/cli/exit_codes.hpp).
class OiioModuleUnavailable : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The module, loaded on the first call (thread-safe). `purpose` says what needed it, for
// the message: "to compare images", "to decode the scene's images", "to write .tif files".
// Throws OiioModuleUnavailable.
const OiioModule& oiioModule(const std::string& purpose);

}  // namespace rasterpipe
