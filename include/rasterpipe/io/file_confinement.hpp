// The confinement rule for files that a scene file names (docs/reliability.md, "Confinement"):
// a glTF buffer or image URI, or a JSON scene's included glTF file, is resolved relative to
// the file that names it and must stay inside that file's folder after normalization, with
// symbolic links followed (std::filesystem::weakly_canonical). Absolute paths and `..`
// escapes are refused unless `--allow-outside PATH` (repeatable) names a folder or file that
// holds the target, on purpose; `file:` URIs and every other scheme are always refused.
//
// Implements: RFC 3986 reference parsing as far as the rule needs it (scheme detection,
// percent-decoding, queries and fragments refused), the check itself, and the message that
// names the file, the element, the reference and the rule.
// Does not implement: `data:` URIs (io/data_uri.hpp: they name no file), network access
// (never), or a defence against a folder changed by someone else between the check and the
// read (the rule is about what a file may name, not about concurrent local attackers).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rasterpipe {

// How a reference is written: a glTF URI is an RFC 3986 URI reference (percent-encoded,
// glTF 2.0 §3.2 "URIs"); a JSON scene's "gltf" value is a plain relative path.
enum class ReferenceSyntax { Uri, Path };

struct FileConfinement {
    // --allow-outside PATH: files inside any of these (a folder, or one file) may be named
    // from anywhere, by relative or absolute paths.
    std::vector<std::filesystem::path> allowOutside;
};

// Resolves `reference`, found at `place` (e.g. "images[2].uri") in `namingFile`, to the file it
// names. Throws InputError (file: namingFile, place: place) naming the reference and the rule
// it breaks. The file need not exist: a missing file is the caller's to report.
std::filesystem::path resolveConfinedReference(const std::string& reference, ReferenceSyntax syntax,
                                               const std::filesystem::path& namingFile, const FileConfinement& rule,
                                               const std::string& place);

// RFC 3986 §2.1 percent-decoding. Throws InputError (namingFile, place) for a '%' not
// followed by two hexadecimal digits and for an encoded NUL.
std::string decodePercentEncoding(std::string_view text, const std::string& namingFile, const std::string& place);

// True when `reference` begins with a URI scheme (RFC 3986 §3.1: a letter, then letters,
// digits, '+', '-' or '.', then ':'); `scheme` receives it, lower-cased.
bool hasUriScheme(std::string_view reference, std::string* scheme = nullptr);

}  // namespace rasterpipe
