// Fuzz target: the comparison reader — `rasterpipe compare ACTUAL EXPECTED` given two
// arbitrary files — must read, check and compare them or throw InputError, never crash or
// read out of bounds; when they compare, the difference picture and the side-by-side
// picture are made and encoded to PNG in memory, as `--diff` and `--side-by-side` write them.
//
// The input: a byte choosing each file's extension (OpenImageIO picks its reader from it
// first, then tries the others), 16 bits little-endian: the actual file's length (15 bits,
// cut to what there is) and, in the top bit, whether to make the side-by-side picture too
// (it draws its labels with a font file: ~100 ms an input, where the rest takes ~5), then
// the bytes of the two files.
//
// Built with libFuzzer (RASTERPIPE_BUILD_FUZZERS=ON) and as a replay driver that runs
// fuzz/corpus/compare and fuzz/regressions/compare under ctest (fuzz/CMakeLists.txt).
#include <algorithm>
#include <cstdint>
#include <string>

#include <OpenImageIO/imageio.h>

#include <rasterpipe/compare/difference_picture.hpp>
#include <rasterpipe/compare/image_comparison.hpp>
#include <rasterpipe/compare/image_output.hpp>
#include <rasterpipe/compare/side_by_side.hpp>
#include <rasterpipe/io/input_error.hpp>

#include "fuzz_bytes.hpp"
#include "fuzz_scratch_file.hpp"

namespace {

// Formats OpenImageIO reads that an image comparison may well be given.
constexpr const char* kExtensions[] = {".png", ".tif", ".exr", ".jpg", ".bmp", ".gif", ".hdr", ".ppm", ".tga", ".webp"};
constexpr unsigned kExtensionCount = sizeof kExtensions / sizeof kExtensions[0];

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace rasterpipe;
    // One thread: OpenImageIO's pools wake a worker per core for a 4×4 image, and on a busy
    // machine the waiting costs more than the work (determinism.sh varies the thread count).
    static const bool oneThread = OIIO::attribute("threads", 1) && OIIO::attribute("exr_threads", 0);
    (void)oneThread;
    fuzz::FuzzBytes in(data, size);
    const std::uint8_t formats = in.byte();
    std::size_t actualLength = in.byte() | std::size_t{in.byte()} << 8;
    const bool sideBySide = actualLength & 0x8000;
    actualLength &= 0x7fff;
    const std::string rest = in.rest();
    const std::size_t actualSize = std::min(actualLength, rest.size());
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(rest.data());
    const auto actual = fuzz::writeScratchFile(std::string("actual") + kExtensions[formats % kExtensionCount], bytes, actualSize);
    const auto expected = fuzz::writeScratchFile(std::string("expected") + kExtensions[(formats / 16) % kExtensionCount],
                                                 bytes + actualSize, rest.size() - actualSize);
    try {
        OIIO::ImageBuf actualImage = compare::readImageForComparison(actual);
        OIIO::ImageBuf expectedImage = compare::readImageForComparison(expected);
        compare::requireComparable(actualImage, actual.string(), expectedImage, expected.string());
        compare::Thresholds thresholds;
        (void)compare::compareImages(actualImage, expectedImage, thresholds);
        OIIO::ImageBuf difference = compare::makeDifferencePicture(actualImage, expectedImage, thresholds);
        (void)compare::encodePng(difference);
        if (sideBySide) (void)compare::encodePng(compare::makeSideBySide(expectedImage, actualImage, difference));
    } catch (const InputError&) {
        // The expected outcome for most inputs.
    }
    return 0;
}
