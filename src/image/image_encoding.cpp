#include <rasterpipe/image/image_encoding.hpp>

#include <algorithm>
#include <cctype>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

bool isOpenExrPath(const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".exr";
}

ImageEncoding imageEncodingFor(const std::filesystem::path& path, int bitDepth, bool alpha, const std::string& option) {
    ImageEncoding encoding;
    encoding.alpha = alpha;
    if (isOpenExrPath(path)) {
        if (bitDepth == 0 || bitDepth == 16) encoding.format = SampleFormat::Half;
        else if (bitDepth == 32) encoding.format = SampleFormat::Float;
        else throw InputError(path.string(), option, "an OpenEXR image holds 16-bit (half) or 32-bit (float) samples");
        return encoding;
    }
    if (bitDepth == 0 || bitDepth == 8) encoding.format = SampleFormat::Unorm8;
    else if (bitDepth == 16) encoding.format = SampleFormat::Unorm16;
    else throw InputError(path.string(), option, "expected 8 or 16 for this format (32 is for .exr)");
    return encoding;
}

}  // namespace rasterpipe
