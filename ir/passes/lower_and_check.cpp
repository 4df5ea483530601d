#include "ir/passes/lower_and_check.h"

#include "ir/passes/passes.h"

namespace zebc::ir {

namespace {

std::optional<Module> checked(std::optional<Module> module, diag::DiagnosticEngine& diags) {
  if (module)
    for (auto& d : run_passes(*module)) diags.report(std::move(d));
  return module;
}

}  // namespace

std::optional<Module> lower_and_check(const std::string& path, const sema::LowerOptions& options,
                                      SourceManager& sources, diag::DiagnosticEngine& diags) {
  return checked(sema::lower_file(path, options, sources, diags), diags);
}

std::optional<Module> lower_and_check(FileId file, const sema::LowerOptions& options, SourceManager& sources,
                                      diag::DiagnosticEngine& diags) {
  return checked(sema::lower_registered(file, options, sources, diags), diags);
}

}  // namespace zebc::ir
