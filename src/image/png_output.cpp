#include <rasterpipe/image/png_output.hpp>

#include <algorithm>
#include <cctype>
#include <string>

#include <rasterpipe/image/png_writer.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>

namespace rasterpipe {

void writeSrgb8Image(const std::filesystem::path& path, const Srgb8Image& image) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".png") {
        writeSrgb8Png(path, image);
    } else {
        oiioModule("to write " + (extension.empty() ? std::string("files without an extension") : extension + " files"))
            .writeSrgb8Image(path, image);
    }
}

void writeImage(const std::filesystem::path& path, const LinearImage& image, const ImageEncoding& encoding) {
    if (encoding.format == SampleFormat::Unorm8) {
        writeSrgb8Image(path, encodeToSrgb8(image, encoding.alpha));
        return;
    }
    oiioModule(encoding.linear() ? "to write OpenEXR images" : "to write 16-bit images").writeImage(path, image, encoding);
}

}  // namespace rasterpipe
