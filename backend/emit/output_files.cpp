#include "backend/emit/output_files.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

namespace zebc::emit {
namespace {
namespace fs = std::filesystem;

fs::path temporary_for(const fs::path& target) {
  return target.parent_path() / fmt::format(".{}.tmp-{}", target.filename().string(), ::getpid());
}

void remove_all(const std::vector<fs::path>& paths) {
  for (const fs::path& p : paths) {
    std::error_code ignored;
    fs::remove(p, ignored);
  }
}

}  // namespace

std::optional<std::string> check_output_path(const fs::path& target) {
  if (target.empty() || target.filename().empty()) return fmt::format("`{}` is not a file name", target.string());
  std::error_code ec;
  if (fs::is_directory(target, ec)) return fmt::format("`{}` is a directory", target.string());
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::exists(parent, ec)) return fmt::format("cannot write `{}`: no such directory `{}`", target.string(), parent.string());
  if (!fs::is_directory(parent, ec)) return fmt::format("cannot write `{}`: `{}` is not a directory", target.string(), parent.string());
  return std::nullopt;
}

std::optional<std::string> write_outputs(const std::vector<OutputFile>& files) {
  for (const OutputFile& f : files)
    if (auto err = check_output_path(f.path)) return err;
  std::vector<fs::path> temporaries;
  for (const OutputFile& f : files) {
    const fs::path tmp = temporary_for(f.path);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      const std::string reason = std::strerror(errno);
      remove_all(temporaries);
      return fmt::format("cannot write `{}`: {}", f.path.string(), reason);
    }
    temporaries.push_back(tmp);
    out.write(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()));
    out.close();
    if (!out) {
      remove_all(temporaries);
      return fmt::format("cannot write `{}`", f.path.string());
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(temporaries[i], files[i].path, ec);
    if (ec) {
      // Earlier renames are done: only the remaining temporaries can be undone.
      remove_all(std::vector<fs::path>(temporaries.begin() + static_cast<long>(i), temporaries.end()));
      return fmt::format("cannot write `{}`: {}", files[i].path.string(), ec.message());
    }
  }
  return std::nullopt;
}

}  // namespace zebc::emit
