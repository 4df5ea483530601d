#include "frontend/source/stdlib_name.h"

#include <filesystem>
#include <system_error>

namespace zebc {

std::string stdlib_name(const std::string& path, const std::string& stdlib_dir) {
  if (stdlib_dir.empty()) return "";
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(fs::path(path), ec);
  if (ec) return "";
  const fs::path root = fs::weakly_canonical(fs::path(stdlib_dir), ec);
  if (ec) return "";
  const fs::path rel = file.lexically_relative(root);
  if (rel.empty() || *rel.begin() == ".." || *rel.begin() == ".") return "";
  return std::string(kStdlibPrefix) + rel.generic_string();
}

std::optional<std::string_view> stdlib_relative(std::string_view name) {
  if (name.substr(0, kStdlibPrefix.size()) != kStdlibPrefix) return std::nullopt;
  return name.substr(kStdlibPrefix.size());
}

}  // namespace zebc
