#include <rasterpipe/io/data_uri.hpp>

#include <algorithm>
#include <cctype>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

namespace {

// The value of a base64 character (RFC 4648 §4, Table 1), or -1.
int base64Value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

std::string lowerCase(std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// "data:image/png;base64,AAAA…" shown in messages without its payload.
std::string shortened(std::string_view uri) {
    std::size_t comma = uri.find(',');
    std::string_view head = uri.substr(0, comma == std::string_view::npos ? std::min<std::size_t>(uri.size(), 40) : comma + 1);
    return std::string(head) + (head.size() < uri.size() ? "…" : "");
}

}  // namespace

bool isDataUri(std::string_view uri) { return uri.size() >= 5 && lowerCase(uri.substr(0, 5)) == "data:"; }

DataUri parseDataUri(std::string_view uri, const std::string& file, const std::string& place) {
    const std::string shown = shortened(uri);
    std::size_t comma = uri.find(',');
    if (!isDataUri(uri) || comma == std::string_view::npos) {
        throw InputError(file, place, "'" + shown + "' is not a data: URI (RFC 2397: data:MEDIATYPE;base64,DATA)");
    }
    std::string_view header = uri.substr(5, comma - 5);
    DataUri out;
    std::size_t semicolon = header.find(';');
    out.mediaType = lowerCase(header.substr(0, semicolon));
    bool base64 = false;
    while (semicolon != std::string_view::npos) {
        std::size_t next = header.find(';', semicolon + 1);
        std::string parameter = lowerCase(header.substr(semicolon + 1, next == std::string_view::npos ? std::string_view::npos : next - semicolon - 1));
        if (parameter == "base64") base64 = true;
        semicolon = next;
    }
    if (!base64) {
        throw InputError(file, place, "'" + shown + "': only base64 data: URIs are read (the header lacks ';base64')");
    }
    out.payload = uri.substr(comma + 1);
    const std::string_view p = out.payload;
    std::size_t padding = 0;
    while (padding < 2 && padding < p.size() && p[p.size() - 1 - padding] == '=') ++padding;
    const std::size_t characters = p.size() - padding;
    for (std::size_t i = 0; i < characters; ++i) {
        if (base64Value(p[i]) < 0) {
            throw InputError(file, place, "'" + shown + "': the base64 data holds '" + std::string(1, p[i]) +
                                              "' at offset " + std::to_string(i) + ", which is not a base64 character (RFC 4648 §4)");
        }
    }
    // Groups of 4 characters make 3 bytes; a last group of 2 or 3 makes 1 or 2; 1 is impossible.
    if (characters % 4 == 1 || (padding > 0 && p.size() % 4 != 0)) {
        throw InputError(file, place, "'" + shown + "': the base64 data is truncated (" + std::to_string(p.size()) +
                                          " characters; RFC 4648 §4)");
    }
    out.decodedSize = characters / 4 * 3 + (characters % 4 == 0 ? 0 : characters % 4 - 1);
    return out;
}

std::vector<unsigned char> decodeBase64(std::string_view payload) {
    std::vector<unsigned char> out;
    out.reserve(payload.size() / 4 * 3 + 2);
    unsigned int bits = 0;
    int bitCount = 0;
    for (char c : payload) {
        int v = base64Value(c);
        if (v < 0) break;  // '=' padding ends the data
        bits = (bits << 6) | static_cast<unsigned int>(v);
        bitCount += 6;
        if (bitCount >= 8) {
            bitCount -= 8;
            out.push_back(static_cast<unsigned char>((bits >> bitCount) & 0xFF));
        }
    }
    return out;
}

}  // namespace rasterpipe
