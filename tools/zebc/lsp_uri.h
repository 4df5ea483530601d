// `file://` URIs (RFC 8089, as editors write them) and the paths they name.
// A document whose URI is not a `file:` one (an unsaved `untitled:` buffer)
// keeps its URI as its path: its `USE`s are then looked for from the
// current directory, and then in the stdlib.
#pragma once

#include <string>
#include <string_view>

namespace zebc::lsp {

// The path of a `file:` URI, percent-decoded; any other URI as it is.
std::string path_from_uri(std::string_view uri);
// The `file://` URI of `path`, made absolute and canonical, percent-encoded.
std::string uri_from_path(std::string_view path);

}  // namespace zebc::lsp
