// `zebc ir FILE [--dep NAME=EXPR]... [--deps FILE.json] [--left-handed]
// [--stdlib DIR]`: lowers FILE to the typed IR, runs the IR passes (KEEP
// propagation, conflicts, dependency order) and prints the IR as stable JSON
// on stdout (schema: docs/ir.md). Diagnostics go to stderr as text; with any
// error nothing is printed on stdout and the exit code is 1.
#include <iostream>
#include <string>
#include <vector>

#include "frontend/diagnostics/render.h"
#include "ir/dump/json.h"
#include "ir/passes/lower_and_check.h"
#include "tools/zebc/command.h"
#include "tools/zebc/sema_options.h"

namespace zebc::driver {
namespace {

int run_ir(std::span<const std::string> args) {
  std::vector<std::string> files;
  SemaArgs sema_args;
  ArgParser ap("ir", "ir FILE [--dep NAME=EXPR]... [--deps FILE.json] [--left-handed] [--stdlib DIR]");
  ap.positionals(&files, "FILE", 1, "the Zebedee file (.zbd) whose signs to print");
  add_sema_options(ap, sema_args);
  if (auto code = ap.parse(args)) return *code;
  if (files.size() != 1) {
    std::cerr << "zebc ir: error: expected one FILE, got " << files.size() << "\n";
    return kExitUsage;
  }
  auto options = lower_options("ir", sema_args);
  if (!options) return kExitUsage;

  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  diag::TextRenderer text(std::cerr);
  diags.add_consumer(&text);

  auto module = ir::lower_and_check(files[0], *options, sources, diags);
  diags.finish();
  if (!module) return kExitUsage;
  if (diags.has_errors()) return kExitInputErrors;

  ir::DumpOptions dump;
  dump.stdlib_dir = options->stdlib_dir;
  std::cout << ir::dump_json(*module, sources, dump);
  std::cout.flush();
  return std::cout ? kExitOk : kExitUsage;
}

const CommandRegistration kRegistration("ir", "print a file's typed IR as JSON (after the IR passes)", run_ir);

}  // namespace
}  // namespace zebc::driver
