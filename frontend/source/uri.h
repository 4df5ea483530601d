// Paths as URIs write them (RFC 3986): the SARIF log's artifact locations
// and the language server's `file://` URIs percent-encode every byte of a
// path but the unreserved characters and `/`.
#pragma once

#include <string>
#include <string_view>

namespace zebc {

// `dossier/ça va.zbd` -> `dossier/%C3%A7a%20va.zbd`.
std::string percent_encoded_path(std::string_view path);
// The inverse; a `%` not followed by two hexadecimal digits is kept.
std::string percent_decoded(std::string_view text);

}  // namespace zebc
