#include "tools/zebc/lsp_uri.h"

#include <filesystem>
#include <system_error>

#include "frontend/source/uri.h"

namespace zebc::lsp {

std::string path_from_uri(std::string_view uri) {
  constexpr std::string_view kScheme = "file://";
  if (uri.substr(0, kScheme.size()) != kScheme) return std::string(uri);
  std::string_view rest = uri.substr(kScheme.size());
  const std::size_t slash = rest.find('/');  // skip an authority (`file://localhost/...`)
  rest = slash == std::string_view::npos ? std::string_view{} : rest.substr(slash);
  return percent_decoded(rest);
}

std::string uri_from_path(std::string_view path) {
  // Through symbolic links (the build tree's `stdlib` is one), so that the
  // editor opens the file itself.
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(std::filesystem::path(path), ec);
  if (!ec) p = std::filesystem::weakly_canonical(p, ec);
  const std::string absolute = (ec ? std::filesystem::path(path) : p).generic_string();
  return "file://" + percent_encoded_path(absolute);
}

}  // namespace zebc::lsp
