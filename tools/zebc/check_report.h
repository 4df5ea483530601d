// The reports of `zebc check` built from its per-file results
// (check_run.h), in the files' order whatever the number of threads: the
// totals and the summary line, the JSON document, the SARIF log and the
// JUnit XML. `run` holds what was reported before any file (a PATH that does
// not exist) with its own source manager.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/zebc/check_run.h"

namespace zebc::driver {

struct CheckRun {
  std::vector<std::string> files;  // in checking order
  const diag::DiagnosticEngine* global = nullptr;  // file-less diagnostics (paths)
  std::vector<FileReport> reports;                 // one per file, same order
  bool solve = true;
  bool werror = false;
  bool show_time = true;  // false: no time anywhere (reproducible output)
  int jobs = 1;
  double acceptance = 0.999;  // the solver's, for printing scores
  double seconds = 0;
};

struct CheckTotals {
  std::size_t files = 0, signs = 0, key_postures = 0, errors = 0, warnings = 0;
  bool io_failure = false;
  std::optional<WorstConstraint> worst_constraint;
  std::optional<WorstKeyPosture> worst_key_posture;
};

CheckTotals totals(const CheckRun& run);

// The summary on stderr, one to three lines each starting `zebc check: `:
// the counts; when solving, the worst constraint and key posture; the time.
std::string summary_text(const CheckRun& run, const CheckTotals& totals);

// {"files": [...], "diagnostics": [...], "signs": [...], "summary": {...}}.
nlohmann::json json_report(const CheckRun& run, const CheckTotals& totals);

// One SARIF 2.1.0 log holding every file's results, in order.
std::string sarif_report(const CheckRun& run);

// JUnit XML: <testsuites> with one <testsuite> per file and one <testcase>
// per SEQUENCE (run with CheckSettings::attribute_signs), a testcase failing
// on an error, or a warning with --werror, its <failure> carrying the
// diagnostics as text; diagnostics outside any sign go to a testcase named
// `(file)`, file-less ones to a testsuite `(paths)`.
std::string junit_report(const CheckRun& run, const CheckTotals& totals);

}  // namespace zebc::driver
