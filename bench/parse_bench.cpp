// Parse throughput over a generated lexicon of 10,000 signs (more than 5 MB),
// built deterministically in memory: the whole lexicon as one file, and one
// file per sign (what `zebc check` over a sign database does); and the time
// to refuse one generated expression of 200,000 terms (NestingTooDeep).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "frontend/diagnostics/engine.h"
#include "frontend/parse/parser.h"
#include "frontend/source/source_manager.h"

namespace {

constexpr int kSigns = 10000;

const char* const kSites[] = {"PA", "T_TIP", "I_TIP", "M_TIP", "WR", "H_BACK", "F_ARM", "EL"};
const char* const kTorso[] = {"ABST", "ST", "NK", "FH", "NO", "CHIN", "MO", "AB"};
const char* const kFingers[] = {"T", "I", "M", "R", "L"};
const char* const kStates[] = {"open", "closed", "bent"};
const char* const kDirs[] = {"UP", "DOWN", "FWD", "BWD", "LEFT", "RIGHT"};
const char* const kSizes[] = {"small", "medium", "large"};

// One sign of roughly 550-700 bytes; `i` picks every choice.
std::string sign(int i) {
  auto pick = [&](const auto& table, int salt) {
    const auto n = std::size(table);
    return table[static_cast<std::size_t>((i * 7 + salt * 13 + (i >> 3)) % static_cast<int>(n))];
  };
  std::string s = fmt::format("SEQUENCE \"sign_{:05}\"\n", i);
  s += fmt::format("  DEP loc = @{} + <{} | {}>\n", pick(kTorso, 1), pick(kDirs, 2), pick(kSizes, 3));
  s += fmt::format("  DEP amp = {}\n", pick(kSizes, 4));
  s += fmt::format("  up := <{} | [amp]> * {}.5\n\n", pick(kDirs, 5), i % 3);
  s += "  KEY_POSTURE(0) {\n    KEEP:\n      For $h = s, w\n";
  s += fmt::format("        #{}_{}($h)\n", pick(kFingers, 6), pick(kStates, 7));
  s += fmt::format("        #{}_{}($h)\n", pick(kFingers, 8), pick(kStates, 9));
  s += "        Orient !palm($h) _|_ UP\n      End\n";
  s += "      Orient NRM!palm(w) along -NRM!palm(s)\n    HERE:\n";
  s += fmt::format("      Place @{}(s) at [loc] - <DIR!index(s,{}) | [amp]>\n", pick(kSites, 10), 1 + i % 3);
  s += fmt::format("      Place @{}(w) at @{}(s) + <{}, 0, {}>\n  }}\n", pick(kSites, 11), pick(kSites, 12),
                   i % 5 - 2, (i % 7) * 0.25);
  s += fmt::format("  TRANSITION({}) {{\n    Accel {}\n", 5 + i % 10, i % 3 - 1);
  s += fmt::format("    Arc @PA(s) : <0, {}, 0>\n  }}\n", (i % 4) * 0.5);
  s += fmt::format("  KEY_POSTURE({}) {{\n    HERE:\n", i % 6);
  s += fmt::format("      Place @{}(s) at [loc] + up + <{} | [amp]>\n", pick(kSites, 13), pick(kDirs, 14));
  s += "  }\n";
  s += fmt::format("End \"sign_{:05}\"\n\n", i);
  return s;
}

const std::vector<std::string>& lexicon() {
  static const std::vector<std::string> signs = [] {
    std::vector<std::string> v;
    v.reserve(kSigns);
    for (int i = 0; i < kSigns; ++i) v.push_back(sign(i));
    return v;
  }();
  return signs;
}

const std::string& lexicon_text() {
  static const std::string text = [] {
    std::string all;
    for (const auto& s : lexicon()) all += s;
    return all;
  }();
  return text;
}

void BM_ParseLexiconOneFile(benchmark::State& state) {
  const std::string& text = lexicon_text();
  for (auto _ : state) {
    zebc::SourceManager sm;
    zebc::diag::DiagnosticEngine diags(sm);
    zebc::FileId f = sm.add_file("lexicon.zbd", text);
    auto file = zebc::parse::parse_file(sm, f, diags);
    if (diags.has_errors()) state.SkipWithError("the generated lexicon has syntax errors");
    benchmark::DoNotOptimize(file.items.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
  state.counters["signs"] = kSigns;
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}

void BM_ParseLexiconPerSign(benchmark::State& state) {
  const auto& signs = lexicon();
  std::size_t bytes = 0;
  for (const auto& s : signs) bytes += s.size();
  for (auto _ : state) {
    zebc::SourceManager sm;
    zebc::diag::DiagnosticEngine diags(sm);
    for (const auto& s : signs) {
      zebc::FileId f = sm.add_file("sign.zbd", s);
      auto file = zebc::parse::parse_file(sm, f, diags);
      benchmark::DoNotOptimize(file.items.data());
    }
    if (diags.has_errors()) state.SkipWithError("the generated lexicon has syntax errors");
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(bytes));
}

// One key posture placing a site at `@ST + <1,0,0> + ...`, `terms` terms.
std::string long_expression(int terms) {
  std::string s = "SEQUENCE \"long\"\n  KEY_POSTURE(0) {\n    Place @PA(s) at @ST";
  for (int i = 1; i < terms; ++i) s += " + <1,0,0>";
  return s + "\n  }\nEnd \"long\"\n";
}

void BM_RefuseLongExpression(benchmark::State& state) {
  const std::string text = long_expression(200000);
  for (auto _ : state) {
    zebc::SourceManager sm;
    zebc::diag::DiagnosticEngine diags(sm);
    zebc::FileId f = sm.add_file("long.zbd", text);
    auto file = zebc::parse::parse_file(sm, f, diags);
    if (diags.diagnostics().size() != 1 || diags.diagnostics()[0].code != zebc::diag::Code::NestingTooDeep)
      state.SkipWithError("the long expression is not refused as nesting too deep, alone");
    benchmark::DoNotOptimize(file.items.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
}

}  // namespace

BENCHMARK(BM_ParseLexiconOneFile)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ParseLexiconPerSign)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RefuseLongExpression)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_MAIN();
