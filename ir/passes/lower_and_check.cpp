#include "ir/passes/lower_and_check.h"

#include "ir/passes/passes.h"

namespace zebc::ir {

std::optional<Module> lower_and_check(const std::string& path, const sema::LowerOptions& options,
                                      SourceManager& sources, diag::DiagnosticEngine& diags) {
  std::optional<Module> module = sema::lower_file(path, options, sources, diags);
  if (module)
    for (auto& d : run_passes(*module)) diags.report(std::move(d));
  return module;
}

}  // namespace zebc::ir
