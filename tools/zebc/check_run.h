// What `zebc check` does to each file, independently of the others (so
// files can be checked on several threads): load and lower it, run the IR
// passes, solve every sign, and keep the diagnostics with the figures the
// summary and the reports need. Each file has its own SourceManager, so no
// state is shared between files but the read-only models.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backend/pipeline/compilation_unit.h"
#include "frontend/diagnostics/engine.h"
#include "frontend/source/source_manager.h"

namespace zebc::driver {

struct CheckSettings {
  // toolchain.params.jobs: the solver's threads for each file; without
  // solving, the toolchain has no models.
  pipeline::Toolchain toolchain;
  bool solve = true;
  // Find every SEQUENCE of the file, even those that failed to lower, and
  // attribute each diagnostic to one (for the JUnit report).
  bool attribute_signs = false;
};

// The lowest constraint score of a file (the summary's "worst score").
struct WorstConstraint {
  double score = 1;
  double residual = 0;
  bool place = true;   // residual in cm (Place) or degrees (Orient)
  std::string quote;   // quote_constraint(...)
  std::string where;   // "key posture 1 of `x`"
  std::string location;  // "file:line:col" of the constraint
};

struct WorstKeyPosture {
  double ik_score = 1;
  std::string where;
  std::string location;  // of the KEY_POSTURE
};

struct SolvedKeyPostureFigures {
  double ik_score = 1, comfort = 1;
  bool accepted = true;
  std::size_t constraints = 0, met = 0;
};

struct SignReport {
  std::string name;
  SourceRange range;     // the SEQUENCE
  bool lowered = false;  // in the module (lowering reported no error for it)
  bool solved = false;
  std::size_t key_postures = 0;  // lowered signs only
  std::vector<SolvedKeyPostureFigures> figures;  // solved signs: one per key posture
  std::vector<std::size_t> diagnostics;          // indices into FileReport::diagnostics()
  double seconds = 0;    // solving time
};

struct FileReport {
  std::string path;
  std::unique_ptr<pipeline::CompilationUnit> unit;  // its sources and diagnostics
  bool io_failure = false;  // the file or the stdlib could not be read (exit 2)
  std::vector<SignReport> signs;        // lowered signs, or every SEQUENCE with attribute_signs
  std::vector<std::size_t> file_level;  // diagnostics attributed to no sign (attribute_signs)
  std::optional<WorstConstraint> worst_constraint;
  std::optional<WorstKeyPosture> worst_key_posture;
  double seconds = 0;

  const SourceManager& sources() const { return unit->sources(); }
  const diag::DiagnosticEngine& diags() const { return unit->diags(); }
  const std::vector<diag::Diagnostic>& diagnostics() const { return unit->diags().diagnostics(); }
  std::size_t lowered_signs() const;
  std::size_t key_postures() const;
};

FileReport check_file(const std::string& path, const CheckSettings& settings);

}  // namespace zebc::driver
