// Loading: the stdlib prelude, the file, and every file reached by `USE`,
// each parsed once (docs/language.md section 3).
//
// Order of the loaded files: the stdlib's *.zbd files (by name, each after
// the files it USEs), then the main file's USEs (depth first, each after the
// files it USEs), then the main file last. A file reached twice (by the
// prelude and a USE, or by two USEs) is loaded once; a USE that reaches a file
// still being loaded is a cycle, reported with the chain of USEs as notes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "frontend/ast/ast.h"
#include "frontend/diagnostics/engine.h"
#include "frontend/source/source_manager.h"

namespace zebc::load {

struct LoadedFile {
  std::string path;  // canonical, the key that makes "each file once"
  ast::File ast;
  bool from_stdlib = false;  // loaded by the prelude (not by a USE of the user's)
};

struct Program {
  std::vector<LoadedFile> files;  // in load order; the main file is last
  bool syntax_errors = false;     // some file had syntax errors (stop after loading)
  const LoadedFile& main() const { return files.back(); }
};

// Loads the prelude from `stdlib_dir` (every *.zbd in it, not recursively),
// then `main` (already registered with `sources`) and its USEs. Returns
// nullopt, after a StdlibUnavailable diagnostic, when `stdlib_dir` is not a
// readable directory. Missing and cyclic USEs are errors in the input
// (UseNotFound, UseCycle), not I/O failures.
std::optional<Program> load_program(FileId main, const std::string& stdlib_dir, SourceManager& sources,
                                    diag::DiagnosticEngine& diags);

}  // namespace zebc::load
