#include "output_template.hpp"

#include <filesystem>
#include <functional>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::cli {

namespace {

constexpr int kMaxFrameDigits = 9;

// Walks `text`, handing literal characters to `literal` and each placeholder to `placeholder`
// (the name, and the zero-padded width for {frame:0N}, 0 for {frame}).
void walkTemplate(const std::string& text, const std::string& option, const std::function<void(char)>& literal,
                  const std::function<void(const std::string& name, int width)>& placeholder) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
            literal(c);
            ++i;
            continue;
        }
        if (c == '}') throw InputError("", option, "a '}' without its '{' in '" + text + "' (write }} for a brace)");
        if (c != '{') {
            literal(c);
            continue;
        }
        const std::size_t close = text.find('}', i);
        if (close == std::string::npos) throw InputError("", option, "a '{' without its '}' in '" + text + "' (write {{ for a brace)");
        const std::string inside = text.substr(i + 1, close - i - 1);
        i = close;
        if (inside == "model" || inside == "camera" || inside == "frame") {
            placeholder(inside, 0);
            continue;
        }
        if (inside.rfind("frame:0", 0) == 0 && inside.size() == 8 && inside[7] >= '1' && inside[7] - '0' <= kMaxFrameDigits) {
            placeholder("frame", inside[7] - '0');
            continue;
        }
        throw InputError("", option, "unknown placeholder {" + inside + "} in '" + text +
                                         "': use {model}, {camera}, {frame} or {frame:0N} (N from 1 to 9)");
    }
}

std::string padded(long frame, int width) {
    std::string digits = std::to_string(frame < 0 ? -frame : frame);
    if (static_cast<int>(digits.size()) < width) digits.insert(0, static_cast<std::size_t>(width) - digits.size(), '0');
    return (frame < 0 ? "-" : "") + digits;
}

std::string valueOf(const std::string& name, const OutputTemplateValues& values) {
    return name == "model" ? values.model : values.camera;
}

}  // namespace

OutputTemplateValues outputTemplateValues(const std::string& scenePath, const std::optional<std::string>& camera) {
    OutputTemplateValues values;
    values.model = std::filesystem::path(scenePath).stem().string();
    if (camera && !camera->empty()) {
        values.camera = *camera;
        for (char& c : values.camera)
            if (c == '/') c = '_';
    }
    return values;
}

bool hasFramePlaceholder(const std::string& text, const std::string& option) {
    bool found = false;
    walkTemplate(text, option, [](char) {}, [&found](const std::string& name, int) { found = found || name == "frame"; });
    return found;
}

std::string expandOutputTemplate(const std::string& text, const OutputTemplateValues& values, std::optional<long> frame,
                                 const std::string& option) {
    std::string result;
    walkTemplate(
        text, option, [&result](char c) { result += c; },
        [&](const std::string& name, int width) {
            if (name != "frame") {
                result += valueOf(name, values);
                return;
            }
            if (!frame) throw InputError("", option, "{frame} is for commands that write several frames (animate, turntable), in '" + text + "'");
            result += padded(*frame, width);
        });
    return result;
}

std::string framePatternFromTemplate(const std::string& text, const OutputTemplateValues& values, const std::string& option) {
    std::string result;
    auto escaped = [&result](const std::string& part) {
        for (char c : part) result += c == '%' ? std::string("%%") : std::string(1, c);
    };
    walkTemplate(
        text, option, [&](char c) { escaped(std::string(1, c)); },
        [&](const std::string& name, int width) {
            if (name != "frame") escaped(valueOf(name, values));
            else result += width == 0 ? std::string("%d") : "%0" + std::to_string(width) + "d";
        });
    return result;
}

}  // namespace rasterpipe::cli
