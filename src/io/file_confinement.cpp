#include <rasterpipe/io/file_confinement.hpp>

#include <algorithm>
#include <cctype>
#include <system_error>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

namespace {

constexpr const char* kRuleReference = "docs/reliability.md, \"Confinement\"";

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// weakly_canonical of an absolute path: '.', '..' and every symbolic link of the part that
// exists resolved, the rest normalized lexically.
std::filesystem::path normalized(const std::filesystem::path& path, std::error_code& error) {
    std::filesystem::path absolute = std::filesystem::absolute(path, error);
    if (error) return {};
    return std::filesystem::weakly_canonical(absolute, error);
}

// True when `path` is `folder` or lies below it, component by component (so that /a/bc is
// not inside /a/b).
bool isInside(const std::filesystem::path& path, const std::filesystem::path& folder) {
    auto p = path.begin();
    for (auto f = folder.begin(); f != folder.end(); ++f, ++p) {
        if (f->empty() && std::next(f) == folder.end()) break;  // a trailing separator
        if (p == path.end() || *p != *f) return false;
    }
    return true;
}

bool allowedOutside(const std::filesystem::path& target, const FileConfinement& rule) {
    for (const std::filesystem::path& allowed : rule.allowOutside) {
        std::error_code error;
        std::filesystem::path root = normalized(allowed, error);
        if (!error && isInside(target, root)) return true;
    }
    return false;
}

[[noreturn]] void refuse(const std::filesystem::path& namingFile, const std::string& place, const std::string& reference,
                         const std::string& why) {
    throw InputError(namingFile.string(), place,
                     "'" + reference + "' is refused: " + why + " (the confinement rule, " + kRuleReference +
                         "; --allow-outside PATH allows files inside PATH on purpose)");
}

}  // namespace

bool hasUriScheme(std::string_view reference, std::string* scheme) {
    // RFC 3986 §3.1: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ), then ':'.
    if (reference.empty() || !std::isalpha(static_cast<unsigned char>(reference[0]))) return false;
    for (std::size_t i = 1; i < reference.size(); ++i) {
        char c = reference[i];
        if (c == ':') {
            if (scheme) {
                scheme->assign(reference.substr(0, i));
                for (char& s : *scheme) s = static_cast<char>(std::tolower(static_cast<unsigned char>(s)));
            }
            return true;
        }
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return false;
    }
    return false;
}

std::string decodePercentEncoding(std::string_view text, const std::string& namingFile, const std::string& place) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            out += text[i];
            continue;
        }
        int high = i + 2 < text.size() ? hexValue(text[i + 1]) : -1;
        int low = i + 2 < text.size() ? hexValue(text[i + 2]) : -1;
        if (high < 0 || low < 0) {
            throw InputError(namingFile, place, "'" + std::string(text) +
                                                    "': a '%' must be followed by two hexadecimal digits (RFC 3986 §2.1)");
        }
        char c = static_cast<char>(high * 16 + low);
        if (c == '\0') throw InputError(namingFile, place, "'" + std::string(text) + "': an encoded NUL (%00) names no file");
        out += c;
        i += 2;
    }
    return out;
}

std::filesystem::path resolveConfinedReference(const std::string& reference, ReferenceSyntax syntax,
                                               const std::filesystem::path& namingFile, const FileConfinement& rule,
                                               const std::string& place) {
    const std::string file = namingFile.string();
    if (reference.empty()) throw InputError(file, place, "an empty reference names no file");
    if (reference.find('\0') != std::string::npos) refuse(namingFile, place, reference, "it holds a NUL character");
    std::string path = reference;
    if (syntax == ReferenceSyntax::Uri) {
        if (reference.find('\\') != std::string::npos) {
            refuse(namingFile, place, reference, "a backslash is not allowed in a URI (RFC 3986 §2; use '/')");
        }
        if (reference.find_first_of("?#") != std::string::npos) {
            refuse(namingFile, place, reference, "a URI that names a file has no query or fragment");
        }
        std::string scheme;
        if (hasUriScheme(reference, &scheme)) {
            refuse(namingFile, place, reference,
                   "the scheme '" + scheme + ":' is not read: a glTF file names files by relative URIs and embeds "
                   "data in data: URIs, nothing else" + std::string(scheme == "file" ? " (for a file outside the folder, write a "
                   "relative or absolute path and allow it with --allow-outside)" : ""));
        }
        if (reference.rfind("//", 0) == 0) refuse(namingFile, place, reference, "a network-path reference (//host/…)");
        path = decodePercentEncoding(reference, file, place);
    }
    std::filesystem::path referenced(path);
    // Why the reference is refused unless --allow-outside covers its target.
    std::string why = referenced.is_absolute() ? "it is an absolute path" : "";

    std::filesystem::path folder = namingFile.parent_path();
    if (folder.empty()) folder = ".";
    std::error_code error;
    const std::filesystem::path root = normalized(folder, error);
    if (error) refuse(namingFile, place, reference, "the folder of the file that names it cannot be resolved: " + error.message());
    const std::filesystem::path target = normalized(referenced.is_absolute() ? referenced : folder / referenced, error);
    if (error) refuse(namingFile, place, reference, "it cannot be resolved: " + error.message());
    if (why.empty() && !isInside(target, root)) {
        why = "it resolves to " + target.string() + ", outside " + root.string() +
              " (the folder of the file that names it; symbolic links followed)";
    }
    if (!why.empty() && !allowedOutside(target, rule)) refuse(namingFile, place, reference, why);
    return target;
}

}  // namespace rasterpipe
