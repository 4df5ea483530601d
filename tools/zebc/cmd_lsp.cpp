// `zebc lsp [--no-solve] [--solve-delay MS] [solver options] [--dep NAME=EXPR]...
//           [--deps FILE.json] [--left-handed] [--stdlib DIR]`:
// the Language Server Protocol over stdin and stdout, for editors
// (docs/editors.md): diagnostics as the text is typed, formatting, the
// outline, hovers, definitions and references, completion, signature help,
// quick fixes, renaming, and the key postures solved in the background.
// The options are those of `zebc check`: the same diagnostics as
// `zebc check` gives for the saved file.
#include <iostream>
#include <string>

#include "tools/zebc/args.h"
#include "tools/zebc/command.h"
#include "tools/zebc/lsp_stdio.h"
#include "tools/zebc/sema_options.h"
#include "tools/zebc/solver_options.h"

namespace zebc::driver {
namespace {

// The delay after the last change before the background solve: long enough
// that typing does not start solves that the next key abandons.
constexpr int kDefaultSolveDelayMs = 500;

std::optional<int> solve_delay(const std::string& text) {
  if (text.empty()) return kDefaultSolveDelayMs;
  try {
    std::size_t used = 0;
    const int ms = std::stoi(text, &used);
    if (used == text.size() && ms >= 0) return ms;
  } catch (const std::exception&) {
  }
  std::cerr << "zebc lsp: error: `--solve-delay " << text << "` must be a number of milliseconds >= 0\n";
  return std::nullopt;
}

int run_lsp(std::span<const std::string> args) {
  SemaArgs sema;
  SolverArgs solver;
  bool no_solve = false, test_hooks = false;
  std::string delay;
  ArgParser ap("lsp", "lsp [--no-solve] [--solve-delay MS] [solver options] [--dep NAME=EXPR]... [--stdlib DIR]");
  ap.flag("--no-solve", &no_solve, "no solving in the background: only lowering and IR diagnostics, no inlay hints");
  ap.option("--solve-delay", &delay, "MS", "solve once the text has been still this long (500)");
  ap.flag("--test-hooks", &test_hooks, "the request `zebc/throwForTesting` (for the test suite)");
  add_solver_options(ap, solver);
  add_sema_options(ap, sema);
  if (auto code = ap.parse(args)) return *code;
  const auto ms = solve_delay(delay);
  const auto options = ms ? lower_options("lsp", sema) : std::nullopt;
  const auto params = options ? solver_params("lsp", solver) : std::nullopt;
  if (!params) return kExitUsage;
  const auto toolchain = load_toolchain("lsp", *options, *params, solver);
  if (!toolchain) return kExitUsage;
  lsp::ServerOptions server;
  server.solve = !no_solve;
  server.solve_delay = std::chrono::milliseconds(*ms);
  server.test_hooks = test_hooks;
  return lsp::serve_stdio(*toolchain, server);
}

const CommandRegistration kRegistration("lsp", "the language server for editors (LSP over stdio)", run_lsp);

}  // namespace
}  // namespace zebc::driver
