// `data:` URIs (RFC 2397) as glTF embeds buffers and images in them (glTF 2.0 §3.2 "URIs"):
// parsed and validated before any of their bytes are decoded, so that a malformed or
// mislabelled one is refused with a message instead of decoding to garbage.
//
// Implements: `data:MEDIATYPE[;PARAMETER=VALUE]…;base64,PAYLOAD`, the media type
// (lower-cased, parameters dropped), strict base64 (RFC 4648 §4: the standard alphabet, '='
// only as the last one or two characters; padding may be omitted, as some exporters do), the
// decoded size computed from the text, and decoding.
// Does not implement: percent-encoded (non-base64) payloads — glTF files use base64, and a
// payload that is not base64 is refused — or line breaks and spaces inside the payload.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rasterpipe {

struct DataUri {
    std::string mediaType;        // "image/png", lower-cased, without parameters
    std::string_view payload;     // the base64 text (a view into the URI)
    std::size_t decodedSize = 0;  // the bytes the payload decodes to
};

// True when `uri` begins with "data:" (any case).
bool isDataUri(std::string_view uri);

// Parses and validates a data: URI found at `place` in `file`; throws InputError naming both
// and what is wrong (no ";base64", a character outside the base64 alphabet at offset N, …).
DataUri parseDataUri(std::string_view uri, const std::string& file, const std::string& place);

// Decodes base64 that parseDataUri validated (or any prefix of it whose length is a
// multiple of 4).
std::vector<unsigned char> decodeBase64(std::string_view payload);

}  // namespace rasterpipe
