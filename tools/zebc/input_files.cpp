#include "tools/zebc/input_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <fmt/format.h>

#include "frontend/diagnostics/load_error.h"
#include "frontend/diagnostics/messages.h"

namespace zebc::driver {

namespace fs = std::filesystem;

namespace {

// Whatever the case of its letters (`.SiGML` as `.sigml`).
bool has_extension(const fs::path& p, const std::vector<std::string>& extensions) {
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

}  // namespace

std::vector<std::string> collect_files(const std::vector<std::string>& paths,
                                       const std::vector<std::string>& extensions, diag::DiagnosticEngine& diags,
                                       bool& io_failure) {
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code ec;
    fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) {
      diags.report(diag::cannot_read({LoadErrorKind::NotFound, path, "no such file or directory"}));
      io_failure = true;
      continue;
    }
    if (!fs::is_directory(status)) {
      files.push_back(path);
      continue;
    }
    std::vector<std::string> found;
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec), end;
    for (; !ec && it != end; it.increment(ec))
      if (has_extension(it->path(), extensions) && it->is_regular_file(ec)) found.push_back(it->path().generic_string());
    if (ec) {
      diags.report(diag::msg::DirectoryUnlistable(std::nullopt, path, ec.message()));

      io_failure = true;
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  std::vector<std::string> unique;
  for (const auto& f : files)
    if (std::find(unique.begin(), unique.end(), f) == unique.end()) unique.push_back(f);
  return unique;
}

}  // namespace zebc::driver
