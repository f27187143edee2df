// Base64 (RFC 4648 §4, the standard alphabet, '=' padding), for data: URIs in the HTML report.
// Not here: decoding, the URL-safe alphabet, line breaks.
#pragma once

#include <string>
#include <string_view>

namespace rasterpipe::compare {

std::string encodeBase64(std::string_view bytes);

}  // namespace rasterpipe::compare
