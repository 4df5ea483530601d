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
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "frontend/diagnostics/load_error.h"
#include "frontend/diagnostics/render.h"
#include "frontend/format/format.h"
#include "frontend/source/source_manager.h"
#include "tools/zebc/args.h"
#include "tools/zebc/command.h"

namespace zebc::driver {
namespace {

namespace fs = std::filesystem;

// Replaces the file `path` names (through symlinks) by `bytes`: a temporary
// file beside it with the same permissions, renamed over it. What failed
// (the file untouched), or nullopt.
std::optional<std::string> replace_file(const fs::path& path, const std::string& bytes) {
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
  return std::nullopt;
}

enum class FmtMode { print, check, in_place };

// What formatting the files found, for the exit code.
struct FmtOutcome {
  bool io_failure = false, input_errors = false, unformatted = false;
};

// One file formatted, and printed, listed or rewritten as `mode` asks.
void format_one(const std::string& path, FmtMode mode, bool many, SourceManager& sources,
                diag::DiagnosticEngine& diags, FmtOutcome& outcome) {
  LoadResult loaded = sources.load_file(path);
  if (!loaded.file) {
    const LoadError& e = *loaded.error;
    diags.report(diag::cannot_read(e));
    outcome.io_failure = true;
    return;
  }
  format::Result r = format::format_file(sources, *loaded.file, diags);
  if (r.status == format::Result::Status::SyntaxErrors) {
    outcome.input_errors = true;
    return;
  }
  if (r.status == format::Result::Status::Internal) {
    std::cerr << fmt::format("zebc fmt: internal error: `{}` left as it is: {}\n", path, r.error);
    outcome.io_failure = true;
    return;
  }
  const bool changed = r.text != sources.contents(*loaded.file);
  if (mode == FmtMode::print) {
    if (many) std::cout << "==> " << path << " <==\n";
    std::cout << r.text;
  } else if (changed && mode == FmtMode::check) {
    std::cout << path << "\n";
    outcome.unformatted = true;
  } else if (changed) {
    if (const auto why = replace_file(path, r.text)) {
      std::cerr << fmt::format("zebc fmt: error: {}\n", *why);
      outcome.io_failure = true;
    }
  }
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
  const FmtMode mode = check ? FmtMode::check : in_place ? FmtMode::in_place : FmtMode::print;
  FmtOutcome outcome;
  for (const auto& path : files) format_one(path, mode, files.size() > 1, sources, diags, outcome);
  diags.finish();
  std::cout.flush();
  if (outcome.io_failure || !std::cout) return kExitUsage;
  return outcome.input_errors || outcome.unformatted ? kExitInputErrors : kExitOk;
}

const CommandRegistration kRegistration("fmt", "print or rewrite files in the canonical layout", run_fmt);

}  // namespace
}  // namespace zebc::driver
