#include "tools/zebc/check_report.h"

#include <cmath>

#include <fmt/format.h>

#include "backend/compile/solve_diagnostics.h"
#include "frontend/diagnostics/render.h"
#include "frontend/source/utf8.h"
#include "frontend/source/xml_text.h"

namespace zebc::driver {
namespace {
using nlohmann::json;

std::string plural(std::size_t n, const char* word) { return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s"); }

// Scores in the JSON report: six decimals, so the document does not carry
// the last bits of floating point.
double rounded(double v) { return std::round(v * 1e6) / 1e6; }

std::string dump(const json& j, int indent = -1) { return j.dump(indent, ' ', false, json::error_handler_t::replace); }

bool fails(const diag::Diagnostic& d, bool werror) {
  return d.severity == diag::Severity::Error || (werror && d.severity == diag::Severity::Warning);
}

json worst_constraint_json(const std::optional<WorstConstraint>& w) {
  if (!w) return nullptr;
  return {{"score", rounded(w->score)},
          {"residual", rounded(w->residual)},
          {"unit", w->place ? "cm" : "deg"},
          {"constraint", w->quote},
          {"key_posture", w->where},
          {"location", w->location}};
}

json worst_key_posture_json(const std::optional<WorstKeyPosture>& w) {
  if (!w) return nullptr;
  return {{"ik_score", rounded(w->ik_score)}, {"key_posture", w->where}, {"location", w->location}};
}

// The diagnostics of one JUnit test case: counted, summed up and rendered.
struct CaseBody {
  std::size_t errors = 0, warnings = 0;
  bool failing = false;
  std::string first;  // the first failing diagnostic's message
  std::string text;
};

CaseBody case_body(const std::vector<diag::Diagnostic>& all, const std::vector<std::size_t>& which,
                   const SourceManager& sources, bool werror) {
  CaseBody b;
  for (std::size_t i : which) {
    const diag::Diagnostic& d = all[i];
    b.errors += d.severity == diag::Severity::Error;
    b.warnings += d.severity == diag::Severity::Warning;
    if (fails(d, werror) && !b.failing) {
      b.failing = true;
      b.first = d.message;
    }
    b.text += diag::render_text(d, sources);
  }
  return b;
}

void write_case(std::string& out, const std::string& classname, const std::string& name, const CaseBody& b,
                std::optional<double> seconds) {
  out += fmt::format("    <testcase classname=\"{}\" name=\"{}\"", xml_escape(classname), xml_escape(name));
  if (seconds) out += fmt::format(" time=\"{:.3f}\"", *seconds);
  if (b.text.empty()) {
    out += "/>\n";
    return;
  }
  out += ">\n";
  if (b.failing) {
    out += fmt::format("      <failure type=\"zebc\" message=\"{}: {}\">", xml_escape(fmt::format("{}, {}", plural(b.errors, "error"), plural(b.warnings, "warning"))),
                       xml_escape(b.first));
    out += xml_escape(b.text);
    out += "</failure>\n";
  } else {
    out += "      <system-out>" + xml_escape(b.text) + "</system-out>\n";
  }
  out += "    </testcase>\n";
}

}  // namespace

CheckTotals totals(const CheckRun& run) {
  CheckTotals t;
  t.files = run.reports.size();
  if (run.global) {
    t.errors += run.global->error_count();
    t.warnings += run.global->warning_count();
  }
  for (const FileReport& r : run.reports) {
    t.signs += r.lowered_signs();
    t.key_postures += r.key_postures();
    t.errors += r.diags().error_count();
    t.warnings += r.diags().warning_count();
    t.io_failure = t.io_failure || r.io_failure;
    if (r.worst_constraint && (!t.worst_constraint || r.worst_constraint->score < t.worst_constraint->score))
      t.worst_constraint = r.worst_constraint;
    if (r.worst_key_posture && (!t.worst_key_posture || r.worst_key_posture->ik_score < t.worst_key_posture->ik_score))
      t.worst_key_posture = r.worst_key_posture;
  }
  return t;
}

std::string summary_text(const CheckRun& run, const CheckTotals& t) {
  std::string out = fmt::format("zebc check: {}, {}, {}: {}, {}\n", plural(t.files, "file"), plural(t.signs, "sign"),
                                plural(t.key_postures, "key posture"), plural(t.errors, "error"),
                                plural(t.warnings, "warning"));
  if (run.solve && t.worst_constraint) {
    const WorstConstraint& w = *t.worst_constraint;
    out += fmt::format("zebc check: worst constraint score {} ({:.2f}{}) at {} in {}: {}\n",
                       compile::format_score(w.score, run.acceptance), w.residual, w.place ? " cm" : "\u00b0",
                       w.location, w.where, w.quote);
  }
  if (run.solve && t.worst_key_posture) {
    const WorstKeyPosture& w = *t.worst_key_posture;
    out += fmt::format("zebc check: lowest key posture IK score {} at {} ({})\n",
                       compile::format_score(w.ik_score, run.acceptance), w.location, w.where);
  }
  if (run.show_time) out += fmt::format("zebc check: {:.2f} s with {}\n", run.seconds, plural(static_cast<std::size_t>(run.jobs), "job"));
  return out;
}

json json_report(const CheckRun& run, const CheckTotals& t) {
  json doc;
  doc["files"] = run.files;
  doc["diagnostics"] = json::array();
  if (run.global)
    for (const auto& d : run.global->diagnostics())
      doc["diagnostics"].push_back(json::parse(diag::render_json(d, run.global->sources())));
  doc["signs"] = json::array();
  for (const FileReport& r : run.reports) {
    for (const auto& d : r.diagnostics()) doc["diagnostics"].push_back(json::parse(diag::render_json(d, r.sources())));
    for (const SignReport& s : r.signs) {
      if (!s.lowered) continue;
      json sign = {{"file", r.path}, {"name", s.name}, {"solved", s.solved}};
      if (s.solved) {
        sign["key_postures"] = json::array();
        for (const SolvedKeyPostureFigures& f : s.figures)
          sign["key_postures"].push_back({{"ik_score", rounded(f.ik_score)},
                                          {"comfort", rounded(f.comfort)},
                                          {"accepted", f.accepted},
                                          {"constraints", f.constraints},
                                          {"met", f.met}});
      }
      doc["signs"].push_back(sign);
    }
  }
  json summary = {{"files", t.files},
                  {"signs", t.signs},
                  {"key_postures", t.key_postures},
                  {"errors", t.errors},
                  {"warnings", t.warnings},
                  {"solved", run.solve}};
  summary["worst_constraint"] = worst_constraint_json(t.worst_constraint);
  summary["worst_key_posture"] = worst_key_posture_json(t.worst_key_posture);
  if (run.show_time) {
    summary["seconds"] = std::round(run.seconds * 1e3) / 1e3;
    summary["jobs"] = run.jobs;
  }
  doc["summary"] = summary;
  return doc;
}

std::string sarif_report(const CheckRun& run) {
  static const std::vector<diag::Diagnostic> none;
  SourceManager empty;
  json log = json::parse(run.global ? diag::render_sarif(run.global->diagnostics(), run.global->sources())
                                    : diag::render_sarif(none, empty));
  json& results = log["runs"][0]["results"];
  for (const FileReport& r : run.reports) {
    if (r.diagnostics().empty()) continue;
    json file_log = json::parse(diag::render_sarif(r.diagnostics(), r.sources()));
    for (auto& result : file_log["runs"][0]["results"]) results.push_back(std::move(result));
    // Every file has the same stdlib: the first one to point into it names it.
    if (file_log["runs"][0].contains("originalUriBaseIds") && !log["runs"][0].contains("originalUriBaseIds"))
      log["runs"][0]["originalUriBaseIds"] = file_log["runs"][0]["originalUriBaseIds"];
  }
  return dump(log, 2);
}

std::string junit_report(const CheckRun& run, const CheckTotals&) {
  std::string suites;
  std::size_t all_tests = 0, all_failures = 0;
  auto suite = [&](const std::string& name, std::size_t tests, std::size_t failures, std::optional<double> seconds,
                   const std::string& cases) {
    suites += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"0\"",
                          xml_escape(name), tests, failures);
    if (seconds) suites += fmt::format(" time=\"{:.3f}\"", *seconds);
    suites += cases.empty() ? "/>\n" : ">\n" + cases + "  </testsuite>\n";
    all_tests += tests;
    all_failures += failures;
  };
  auto time_of = [&](double s) { return run.show_time ? std::optional<double>(s) : std::nullopt; };

  if (run.global && !run.global->diagnostics().empty()) {
    std::vector<std::size_t> every(run.global->diagnostics().size());
    for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
    const CaseBody b = case_body(run.global->diagnostics(), every, run.global->sources(), run.werror);
    std::string cases;
    write_case(cases, "(paths)", "(paths)", b, std::nullopt);
    suite("(paths)", 1, b.failing, std::nullopt, cases);
  }
  for (const FileReport& r : run.reports) {
    std::string cases;
    std::size_t tests = 0, failures = 0;
    std::vector<std::size_t> file_level = r.file_level;
    if (r.io_failure || r.signs.empty()) {
      // Nothing was attributed: every diagnostic belongs to the file.
      file_level.clear();
      for (std::size_t i = 0; i < r.diagnostics().size(); ++i) file_level.push_back(i);
    }
    if (!file_level.empty()) {
      const CaseBody b = case_body(r.diagnostics(), file_level, r.sources(), run.werror);
      write_case(cases, r.path, "(file)", b, std::nullopt);
      ++tests;
      failures += b.failing;
    }
    for (const SignReport& s : r.signs) {
      const CaseBody b = case_body(r.diagnostics(), s.diagnostics, r.sources(), run.werror);
      write_case(cases, r.path, s.name, b, s.solved ? time_of(s.seconds) : std::nullopt);
      ++tests;
      failures += b.failing;
    }
    suite(r.path, tests, failures, time_of(r.seconds), cases);
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format("<testsuites name=\"zebc check\" tests=\"{}\" failures=\"{}\" errors=\"0\"", all_tests, all_failures);
  if (run.show_time) out += fmt::format(" time=\"{:.3f}\"", run.seconds);
  out += ">\n" + suites + "</testsuites>\n";
  return out;
}

}  // namespace zebc::driver
