// `zebc fmt FILE... [--check | -i]`: rewrites Zebedee files in the canonical
// layout (docs/fmt.md), comments kept.
//
//   no flag   the formatted text on stdout (with several files, each after a
//             `==> FILE <==` header line);
//   --check   prints the name of each file that is not in the canonical
//             layout, one a line, and exits 1 if there is any;
//   -i        rewrites, in place, each file that is not (atomically: a
//             temporary file beside it, then a rename; its permissions kept).
// A file with syntax errors is never formatted: its diagnostics are printed
// on stderr (as `zebc parse` prints them) and the exit code is 1. Exit 2 on
// a usage or I/O error, or if the formatter's own checks fail (a bug: the
// file is left untouched and the reason printed).
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "frontend/diagnostics/render.h"
#include "frontend/format/format.h"
#include "frontend/source/source_manager.h"
#include "tools/zebc/args.h"
#include "tools/zebc/command.h"

namespace zebc::driver {
namespace {

namespace fs = std::filesystem;

diag::Code load_error_code(LoadErrorKind k) {
  switch (k) {
    case LoadErrorKind::NotFound: return diag::Code::FileNotFound;
    case LoadErrorKind::IsDirectory: return diag::Code::FileIsDirectory;
    case LoadErrorKind::Unreadable:
    case LoadErrorKind::TooLarge: return diag::Code::FileUnreadable;
  }
  return diag::Code::FileUnreadable;
}

// Replaces the file `path` names (through symlinks) by `bytes`: a temporary
// file beside it with the same permissions, renamed over it. Empty on
// success, else what failed (the file is untouched).
std::string replace_file(const fs::path& path, const std::string& bytes) {
  std::error_code ec;
  fs::path target = fs::canonical(path, ec);
  if (ec) return fmt::format("cannot resolve `{}`: {}", path.string(), ec.message());
  fs::perms perms = fs::status(target, ec).permissions();
  if (ec) return fmt::format("cannot stat `{}`: {}", target.string(), ec.message());
  fs::path tmp = target.parent_path() / fmt::format(".{}.zebc-fmt-{}", target.filename().string(), ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return fmt::format("cannot create `{}`: {}", tmp.string(), std::strerror(errno));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      return fmt::format("cannot write `{}`", tmp.string());
    }
  }
  fs::permissions(tmp, perms, ec);
  if (!ec) fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    return fmt::format("cannot replace `{}`: {}", target.string(), ec.message());
  }
  return {};
}

int run_fmt(std::span<const std::string> args) {
  std::vector<std::string> files;
  bool check = false, in_place = false;
  std::string stdlib;
  ArgParser ap("fmt", "fmt FILE... [--check | -i]");
  ap.positionals(&files, "FILE", 1, "Zebedee source files (.zbd)");
  ap.flag("--check", &check, "list the files not in the canonical layout; exit 1 if any");
  ap.flag("--in-place", &in_place, "rewrite the files not in the canonical layout");
  ap.alias("-i", "--in-place");
  ap.option("--stdlib", &stdlib, "DIR", "standard library directory (unused by fmt)");
  if (auto code = ap.parse(args)) return *code;
  if (check && in_place) {
    std::cerr << "zebc fmt: error: --check and -i exclude each other\n";
    return kExitUsage;
  }
  (void)resolve_stdlib(stdlib);

  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  diag::TextRenderer renderer(std::cerr);
  diags.add_consumer(&renderer);

  bool io_failure = false, input_errors = false, unformatted = false;
  for (const auto& path : files) {
    LoadResult loaded = sources.load_file(path);
    if (!loaded.file) {
      const LoadError& e = *loaded.error;
      diags.report(diag::Diagnostic::make(load_error_code(e.kind), fmt::format("cannot read `{}`: {}", e.path, e.reason)));
      io_failure = true;
      continue;
    }
    format::Result r = format::format_file(sources, *loaded.file, diags);
    if (r.status == format::Result::Status::SyntaxErrors) {
      input_errors = true;
      continue;
    }
    if (r.status == format::Result::Status::Internal) {
      std::cerr << fmt::format("zebc fmt: internal error: `{}` left as it is: {}\n", path, r.error);
      io_failure = true;
      continue;
    }
    bool changed = r.text != sources.contents(*loaded.file);
    if (check) {
      if (changed) {
        std::cout << path << "\n";
        unformatted = true;
      }
    } else if (in_place) {
      if (changed) {
        if (std::string e = replace_file(path, r.text); !e.empty()) {
          std::cerr << fmt::format("zebc fmt: error: {}\n", e);
          io_failure = true;
        }
      }
    } else {
      if (files.size() > 1) std::cout << "==> " << path << " <==\n";
      std::cout << r.text;
    }
  }
  diags.finish();
  std::cout.flush();
  if (io_failure || !std::cout) return kExitUsage;
  return input_errors || unformatted ? kExitInputErrors : kExitOk;
}

const CommandRegistration kRegistration("fmt", "print or rewrite files in the canonical layout", run_fmt);

}  // namespace
}  // namespace zebc::driver
