// The files of tests/eval/ lowered as `zebc compile` lowers them (the stdlib
// of the source tree, the IR passes run), for the tests that solve them.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "frontend/diagnostics/engine.h"
#include "ir/passes/passes.h"
#include "ir/sema/lower.h"

namespace zebc::testing {

inline ir::Module lower_eval_file(const std::string& name) {
  const std::string root = ZEBC_SOURCE_DIR;
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  sema::LowerOptions options;
  options.stdlib_dir = root + "/stdlib";
  std::optional<ir::Module> m = sema::lower_file(root + "/tests/eval/" + name, options, sources, diags);
  if (!m) throw std::runtime_error("tests/eval/" + name + " does not lower");
  for (auto& d : ir::run_passes(*m)) diags.report(std::move(d));
  if (diags.has_errors()) throw std::runtime_error("tests/eval/" + name + " has errors");
  return std::move(*m);
}

}  // namespace zebc::testing
