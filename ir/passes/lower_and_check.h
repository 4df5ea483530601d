// What every command that compiles a file does before anything else
// (`zebc compile`, `ir`, `check`, `eval`, the benches): lower it to the IR
// (sema::lower_file), then run the IR passes on the module (run_passes),
// every diagnostic of both reported to one engine.
#pragma once

#include <optional>
#include <string>

#include "frontend/diagnostics/engine.h"
#include "frontend/source/source_manager.h"
#include "ir/ir.h"
#include "ir/sema/lower.h"

namespace zebc::ir {

// nullopt on an I/O failure (lower_file's: exit code 2), after reporting it;
// otherwise the module, the errors in the input in `diags`.
std::optional<Module> lower_and_check(const std::string& path, const sema::LowerOptions& options,
                                      SourceManager& sources, diag::DiagnosticEngine& diags);
// The same on a file already registered with `sources` (an editor's buffer,
// a test's text): sema::lower_registered, then the passes.
std::optional<Module> lower_and_check(FileId file, const sema::LowerOptions& options, SourceManager& sources,
                                      diag::DiagnosticEngine& diags);

}  // namespace zebc::ir
