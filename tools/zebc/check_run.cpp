#include "tools/zebc/check_run.h"

#include <chrono>
#include <variant>

#include <fmt/format.h>

#include "backend/compile/solve_diagnostics.h"
#include "backend/compile/solve_module.h"
#include "frontend/parse/parser.h"
#include "frontend/sigml/import.h"
#include "ir/passes/notes.h"
#include "ir/passes/lower_and_check.h"

namespace zebc::driver {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Where a range came from, for a translated file (a `.sigml`'s Zebedee), as
// its diagnostics say.
std::string location(const SourceManager& sources, SourceRange r) {
  if (!r.valid()) return "";
  if (const std::optional<SourceRange> from = sources.origin(r)) r = *from;
  LineColumn lc = sources.line_column(r.file, r.begin);
  return fmt::format("{}:{}:{}", sources.display_name(r.file), lc.line, lc.column);
}

SignReport sign_report(std::string name, SourceRange range) {
  SignReport r;
  r.name = std::move(name);
  r.range = range;
  return r;
}

bool inside(SourceRange inner, SourceRange outer) {
  return inner.valid() && outer.valid() && inner.file == outer.file && inner.begin >= outer.begin &&
         inner.end <= outer.end;
}

// Every SEQUENCE of the file as written, including those that failed to
// lower (parsed again, quietly: its syntax errors are already reported). A
// SiGML file's are those of its translation, `PATH.zbd`.
std::vector<SignReport> sequences_of(const SourceManager& sources, const std::string& path) {
  std::vector<SignReport> out;
  const std::string zebedee = sigml::is_sigml_path(path) ? path + ".zbd" : path;
  for (std::uint32_t i = 0; i < sources.file_count(); ++i) {
    if (sources.name(FileId{i}) != zebedee) continue;
    diag::DiagnosticEngine quiet(sources);
    const ast::File file = parse::parse_file(sources, FileId{i}, quiet);
    for (const ast::Item& item : file.items)
      if (const auto* seq = std::get_if<ast::Sequence>(&item)) out.push_back(sign_report(seq->name, seq->range));
    break;
  }
  return out;
}

// The sign a diagnostic of lowering or of the passes belongs to: the first
// of its primary range, notes and labels inside a SEQUENCE (a constraint
// expanded from a stdlib macro has its call inside the sign).
std::optional<std::size_t> sign_of(const diag::Diagnostic& d, const std::vector<SignReport>& signs) {
  std::vector<SourceRange> ranges;
  if (d.range) ranges.push_back(*d.range);
  for (const auto& n : d.notes)
    if (n.range) ranges.push_back(*n.range);
  for (const auto& l : d.labels) ranges.push_back(l.range);
  for (const SourceRange& r : ranges)
    for (std::size_t s = 0; s < signs.size(); ++s)
      if (inside(r, signs[s].range)) return s;
  return std::nullopt;
}

void record_figures(FileReport& report, SignReport& sign_report, const ir::Sign& sign,
                    const compile::SolvedSign& solved) {
  const SourceManager& sources = *report.sources;
  for (const compile::SolvedKeyPosture& kp : solved.key_postures) {
    SolvedKeyPostureFigures f;
    f.ik_score = kp.solution.ik_score;
    f.comfort = kp.solution.comfort;
    f.accepted = kp.solution.accepted;
    f.constraints = kp.solution.constraints.size();
    const std::string where = ir::posture_label(sign, kp.key_posture);
    for (std::size_t i = 0; i < kp.solution.constraints.size() && i < kp.problem.ids.size(); ++i) {
      const solver::ConstraintResult& c = kp.solution.constraints[i];
      f.met += c.met;
      if (report.worst_constraint && c.score >= report.worst_constraint->score) continue;
      const ir::Constraint& ic = sign.constraint(kp.problem.ids[i]);
      report.worst_constraint = WorstConstraint{c.score, c.residual, c.kind == solver::ConstraintKind::place,
                                                compile::quote_constraint(sources, ic), where,
                                                location(sources, ic.range)};
    }
    if (!report.worst_key_posture || f.ik_score < report.worst_key_posture->ik_score)
      report.worst_key_posture =
          WorstKeyPosture{f.ik_score, where, location(sources, sign.key_postures[kp.key_posture].range)};
    sign_report.figures.push_back(f);
  }
}

}  // namespace

std::size_t FileReport::lowered_signs() const {
  std::size_t n = 0;
  for (const auto& s : signs) n += s.lowered;
  return n;
}

std::size_t FileReport::key_postures() const {
  std::size_t n = 0;
  for (const auto& s : signs) n += s.key_postures;
  return n;
}

FileReport check_file(const std::string& path, const CheckSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  FileReport report;
  report.path = path;
  report.sources = std::make_unique<SourceManager>();
  report.diags = std::make_unique<diag::DiagnosticEngine>(*report.sources);
  auto module = ir::lower_and_check(path, settings.lower, *report.sources, *report.diags);
  if (!module) {
    report.io_failure = true;
    report.seconds = seconds_since(t0);
    return report;
  }
  const std::size_t before_solving = report.diags->diagnostics().size();

  // One report per sign of the module, or per SEQUENCE of the file.
  std::vector<std::size_t> report_of(module->signs.size());
  if (settings.attribute_signs) report.signs = sequences_of(*report.sources, path);
  for (std::size_t s = 0; s < module->signs.size(); ++s) {
    const ir::Sign& sign = module->signs[s];
    std::size_t at = report.signs.size();
    for (std::size_t k = 0; k < report.signs.size(); ++k)
      if (report.signs[k].range == sign.range) at = k;
    if (at == report.signs.size()) report.signs.push_back(sign_report(sign.name, sign.range));
    report.signs[at].lowered = true;
    report.signs[at].key_postures = sign.key_postures.size();
    report_of[s] = at;
  }
  if (settings.attribute_signs) {
    for (std::size_t i = 0; i < before_solving; ++i) {
      if (auto s = sign_of(report.diags->diagnostics()[i], report.signs)) report.signs[*s].diagnostics.push_back(i);
      else report.file_level.push_back(i);
    }
  }

  // Solving needs a module without errors (a cycle or a conflict leaves the
  // constraints unsolvable as written).
  if (settings.solve && settings.model && !report.diags->has_errors()) {
    for (std::uint32_t s = 0; s < module->signs.size(); ++s) {
      const auto ts = std::chrono::steady_clock::now();
      const ir::Sign& sign = module->signs[s];
      const compile::SolvedSign solved = compile::solve_sign(*settings.model, sign, s, settings.params, settings.comfort);
      SignReport& sr = report.signs[report_of[s]];
      sr.solved = true;
      record_figures(report, sr, sign, solved);
      for (auto& d : compile::sign_diagnostics(*settings.model, sign, solved, settings.params, *report.sources)) {
        sr.diagnostics.push_back(report.diags->diagnostics().size());
        report.diags->report(std::move(d));
      }
      sr.seconds = seconds_since(ts);
    }
  }
  report.seconds = seconds_since(t0);
  return report;
}

}  // namespace zebc::driver
