// Semantic analysis: from a Zebedee file to the typed, fully expanded IR.
//
// lower_file runs the frontend's middle stages on one file, in order:
//   1. loading   (frontend/load): the stdlib prelude (every stdlib/*.zbd), the
//                file, its `USE`s (relative to the using file, then the
//                stdlib; each file once; cycles and missing files diagnosed);
//   2. expansion (ir/sema/expand): macros and `For` loops, hygienic
//                (arguments are evaluated in the caller's scope; a macro body
//                sees only its `$params` and its own aliases), with the
//                expansion stack kept in each ir::Constraint and as notes;
//   3. resolution of sites, bones, phalanx ranges (against the vocabulary of
//                stdlib/skeleton.json), macros, DEPs, aliases, variables and
//                hands (s/w bound to sides by `handedness`);
//   4. type checking (docs/language.md section 5) and constant folding;
//   5. dependency binding: defaults, then the --deps JSON file, then --dep
//                overrides (the command line wins); unused DEP warnings.
//
// What it produces, per SEQUENCE of the file (not of USEd files), in source
// order: an ir::Sign with key_postures / transitions / constraints in source
// order, each Constraint's scope Here or Keep as written (Kept, KEEP
// propagation, dependency ordering, depends_on/live and conflicts are the IR
// passes' job, ir/passes), and deps[] with `used` set.
//
// IR guarantees (the passes may rely on them):
//   - a Sign is in the module only if lowering it reported no error, so every
//     Sign satisfies key_postures.size() == transitions.size() + 1 and every
//     ExprId / ConstraintId in it is valid;
//   - every expression node is referenced from exactly one place (a variable,
//     alias or DEP used twice is copied), so a pass may rewrite a target's
//     subtree in place (e.g. into ir::TargetOf) without touching another;
//   - constants are folded: an expression whose leaves are all constants is
//     one ConstNumber / ConstVector node; sizes are lengths in skeleton units
//     (small 0.5, medium 1, large 2);
//   - a Place target has type Point; an Orient target has type Direction (a
//     constant one is normalised; a non-constant one must be normalised by
//     whoever evaluates it); an Arc bulge has type Vector;
//   - DEP values are bound: `[name]` is replaced by a copy of the bound value,
//     DepBinding::value holds it too (deps[i].value is an expression of the
//     Sign like any other, not referenced by any constraint);
//   - KeyPosture::constraints lists the posture's constraints in source
//     (expansion) order; Transition::kept is left empty.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frontend/diagnostics/engine.h"
#include "frontend/source/source_manager.h"
#include "ir/ir.h"

namespace zebc::sema {

struct LowerOptions {
  // Which side the strong hand `s` is (right-handed by default; `w` is the other).
  ir::Handedness handedness = ir::Handedness::Right;
  // `--dep NAME=EXPR` overrides in command-line order: {NAME, EXPR text}. EXPR
  // is parsed as a Zebedee expression; a later one for the same name wins.
  std::vector<std::pair<std::string, std::string>> dep_overrides;
  // `--deps FILE.json`: {"name": "expr text", ...}; "" for none. --dep wins
  // over the file.
  std::string deps_json_path;
  // The standard library: skeleton.json (the vocabulary) and the *.zbd prelude.
  std::string stdlib_dir;
  // Limits, each with its own diagnostic (docs/language.md section 4).
  std::size_t max_macro_depth = 64;
  std::size_t max_constraints_per_key_posture = 100000;
};

// Lowers the file at `path`. Returns std::nullopt on an I/O failure (the file,
// the stdlib or the --deps file unreadable: exit code 2), after reporting it.
// Otherwise returns the module; errors in the input are in `diags`
// (diags.has_errors(): exit code 1) and the signs that had errors are left
// out of the module.
std::optional<ir::Module> lower_file(const std::string& path, const LowerOptions& options,
                                     SourceManager& sources, diag::DiagnosticEngine& diags);

// The same on a file already registered with `sources` (tests, stdin, editors):
// `USE` paths are resolved relative to the file's name.
std::optional<ir::Module> lower_loaded(FileId file, const LowerOptions& options,
                                       SourceManager& sources, diag::DiagnosticEngine& diags);
// A registered file of either kind, told by its name: a `.sigml` through its
// Zebedee translation (docs/sigml.md), any other as Zebedee (lower_loaded).
// lower_file is reading the file, then this.
std::optional<ir::Module> lower_registered(FileId file, const LowerOptions& options, SourceManager& sources,
                                           diag::DiagnosticEngine& diags);

}  // namespace zebc::sema
