#include "tools/zebc/check_run.h"

#include <chrono>
#include <variant>

#include <fmt/format.h>

#include "backend/compile/solve_diagnostics.h"
#include "frontend/parse/parser.h"
#include "frontend/sigml/import.h"
#include "ir/passes/notes.h"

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
  for (FileId f : sources.files()) {
    if (sources.name(f) != zebedee) continue;
    diag::DiagnosticEngine quiet(sources);
    const ast::File file = parse::parse_file(sources, f, quiet);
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
  const SourceManager& sources = report.sources();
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
      report.worst_constraint = WorstConstraint{c.score, c.residual, c.kind == solver::ConstraintKind::Place,
                                                compile::quote_constraint(sources, ic), where,
                                                location(sources, ic.range)};
    }
    if (!report.worst_key_posture || f.ik_score < report.worst_key_posture->ik_score)
      report.worst_key_posture =
          WorstKeyPosture{f.ik_score, where, location(sources, sign.key_postures[kp.key_posture].range)};
    sign_report.figures.push_back(f);
  }
}

// One report per sign of the module, or per SEQUENCE of the file (with
// attribute_signs, which also gives each diagnostic so far its sign): the
// index of each module sign's report.
std::vector<std::size_t> sign_reports(FileReport& report, const CheckSettings& settings) {
  const ir::Module& module = report.unit->module();
  std::vector<std::size_t> report_of(module.signs.size());
  if (settings.attribute_signs) report.signs = sequences_of(report.sources(), report.path);
  for (std::size_t s = 0; s < module.signs.size(); ++s) {
    const ir::Sign& sign = module.signs[s];
    std::size_t at = report.signs.size();
    for (std::size_t k = 0; k < report.signs.size(); ++k)
      if (report.signs[k].range == sign.range) at = k;
    if (at == report.signs.size()) report.signs.push_back(sign_report(sign.name, sign.range));
    report.signs[at].lowered = true;
    report.signs[at].key_postures = sign.key_postures.size();
    report_of[s] = at;
  }
  if (!settings.attribute_signs) return report_of;
  for (std::size_t i = 0; i < report.diagnostics().size(); ++i) {
    if (auto s = sign_of(report.diagnostics()[i], report.signs)) report.signs[*s].diagnostics.push_back(i);
    else report.file_level.push_back(i);
  }
  return report_of;
}

// Solves sign by sign, so each sign's time and diagnostics are its own.
void solve_signs(FileReport& report, const std::vector<std::size_t>& report_of) {
  pipeline::CompilationUnit& unit = *report.unit;
  for (std::uint32_t s = 0; s < unit.module().signs.size(); ++s) {
    const auto ts = std::chrono::steady_clock::now();
    const std::size_t before = report.diagnostics().size();
    const compile::SolvedSign& solved = unit.solve_sign(s);
    SignReport& sr = report.signs[report_of[s]];
    sr.solved = true;
    record_figures(report, sr, unit.module().signs[s], solved);
    for (std::size_t i = before; i < report.diagnostics().size(); ++i) sr.diagnostics.push_back(i);
    sr.seconds = seconds_since(ts);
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
  report.unit = std::make_unique<pipeline::CompilationUnit>(path, settings.toolchain);
  if (!report.unit->lower()) {
    report.io_failure = true;
    report.seconds = seconds_since(t0);
    return report;
  }
  const std::vector<std::size_t> report_of = sign_reports(report, settings);
  if (settings.solve && report.unit->solvable()) solve_signs(report, report_of);
  report.seconds = seconds_since(t0);
  return report;
}

}  // namespace zebc::driver
