// Output names from templates: the -o of render, animate and turntable may hold placeholders
// in braces, expanded for each file written.
//
//   {model}       the stem of the SCENE file's name: scenes/duck.glb → duck
//   {camera}      the --camera value as given (an index or a name), or "default" without one;
//                 a '/' in a name becomes '_', so it cannot reach another folder
//   {frame}       the frame number in decimal: animate's frame, turntable's 0 … FRAMES − 1
//   {frame:0N}    the same, zero-padded to N digits (1 ≤ N ≤ 9): {frame:04} → 0007
//   {{ and }}     a literal brace
// Anything else in braces is refused (exit 2) naming it and the option. `render` writes one
// picture: {frame} is refused there. In animate, a name with {frame…} replaces the %04d
// pattern (and '%' is then an ordinary character); without it, %d / %0Nd keep their meaning.
//
// Implements: parsing and expanding. Does not implement: choosing the values (each command),
// checking the expanded name (extension, folder: each command, as for a plain name).
#pragma once

#include <optional>
#include <string>

namespace rasterpipe::cli {

struct OutputTemplateValues {
    std::string model;
    std::string camera = "default";
};

// The values for a SCENE path and an optional --camera word.
OutputTemplateValues outputTemplateValues(const std::string& scenePath, const std::optional<std::string>& camera);

// True when `text` holds {frame} or {frame:0N} (after checking every placeholder: throws
// InputError naming `option` for a bad one).
bool hasFramePlaceholder(const std::string& text, const std::string& option = "-o");

// `text` with every placeholder replaced; {frame…} needs `frame` (InputError naming `option`
// when it is absent: "{frame} is for commands that write several frames").
std::string expandOutputTemplate(const std::string& text, const OutputTemplateValues& values,
                                 std::optional<long> frame = std::nullopt, const std::string& option = "-o");

// For animate: {model} and {camera} expanded, {frame:0N} turned into %0Nd and every other '%'
// into %%, the printf-style pattern animation/frame_plan.hpp's FramePattern reads.
std::string framePatternFromTemplate(const std::string& text, const OutputTemplateValues& values,
                                     const std::string& option = "-o");

}  // namespace rasterpipe::cli
