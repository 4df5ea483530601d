// Robustness beyond the parser: deterministic mutants of the examples and the
// stdlib prelude go through the whole front half of the pipeline — loading
// with the prelude, macro and loop expansion, name resolution, type checking,
// dependency binding, the IR passes and the JSON dump. For each: no exception
// escapes, every diagnostic range lies inside a file the source manager knows,
// and a module comes back with the invariants the backend relies on.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "frontend/diagnostics/engine.h"
#include "frontend/source/source_manager.h"
#include "ir/dump/json.h"
#include "ir/passes/passes.h"
#include "ir/sema/lower.h"
#include "tests/support/mutations.h"

using namespace zebc;
using namespace zebc::testing::mutations;

namespace {

constexpr int kShards = 4;
constexpr int kInputsPerShard = 1000;  // each mutant also loads and expands the prelude

bool inside(const SourceManager& sm, SourceRange r) {
  if (!r.valid()) return true;  // a diagnostic may have no location (e.g. a command-line override)
  if (!sm.files().contains(r.file)) return false;
  return r.begin <= r.end && r.end <= sm.contents(r.file).size();
}

void check_module(const ir::Module& module) {
  for (const ir::Sign& sign : module.signs) {
    ASSERT_EQ(sign.key_postures.size(), sign.transitions.size() + 1) << sign.name;
    for (const ir::KeyPosture& kp : sign.key_postures)
      for (ir::ConstraintId c : kp.constraints) {
        ASSERT_TRUE(sign.constraints.contains(c));
        const ir::Constraint& constraint = sign.constraint(c);
        ASSERT_TRUE(sign.exprs.contains(constraint.target));
        for (ir::ConstraintId d : constraint.depends_on) EXPECT_TRUE(sign.constraints.contains(d));
      }
    for (const ir::Transition& t : sign.transitions)
      for (ir::ConstraintId c : t.kept) EXPECT_TRUE(sign.constraints.contains(c));
  }
}

void check_input(const std::string& input) {
  SourceManager sm;
  diag::DiagnosticEngine diags(sm);
  FileId f = sm.add_file(std::string(ZEBC_SOURCE_DIR) + "/examples/mutant.zbd", input);
  sema::LowerOptions options;
  options.stdlib_dir = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
  std::optional<ir::Module> module;
  ASSERT_NO_THROW(module = sema::lower_loaded(f, options, sm, diags));
  ASSERT_TRUE(module.has_value()) << "the stdlib is there: only I/O failures give no module";
  std::vector<diag::Diagnostic> pass_diags;
  ASSERT_NO_THROW(pass_diags = ir::run_passes(*module));
  check_module(*module);
  if (!diags.has_errors()) {
    std::string dump;
    ASSERT_NO_THROW(dump = ir::dump_json(*module, sm));
    EXPECT_FALSE(dump.empty());
  }
  auto check_ranges = [&](const diag::Diagnostic& d) {
    if (d.range) {
      EXPECT_TRUE(inside(sm, *d.range)) << d.message;
    }
    for (const auto& l : d.labels) EXPECT_TRUE(inside(sm, l.range)) << d.message;
    for (const auto& n : d.notes) {
      if (n.range) {
        EXPECT_TRUE(inside(sm, *n.range)) << d.message;
      }
    }
    EXPECT_FALSE(d.message.empty());
  };
  for (const auto& d : diags.diagnostics()) check_ranges(d);
  for (const auto& d : pass_diags) check_ranges(d);
}

class SemaMutation : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(SemaMutation, MutantsNeverCrashAndKeepTheIrWellFormed) {
  const auto pool = seeds({"examples", "stdlib"});
  ASSERT_FALSE(pool.empty());
  Rng rng{0x5E3A0000ull + static_cast<std::uint64_t>(GetParam())};
  for (int i = 0; i < kInputsPerShard; ++i) {
    std::string input = mutate(pool, rng);
    check_input(input);
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "failing input (shard " << GetParam() << ", #" << i
                    << "): " << ::testing::PrintToString(input);
      return;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shards, SemaMutation, ::testing::Range(0, kShards));

// Inputs built to exhaust expansion: the limits must stop them with a diagnostic.
TEST(SemaMutationExtremes, ExpansionLimitsHold) {
  const std::string recursion =
      "MACRO a($h) #b($h) End MACRO b($h) #a($h) End\n"
      "SEQUENCE \"r\" KEY_POSTURE(0) { #a(s) } End \"r\"\n";
  std::string loops = "SEQUENCE \"l\" KEY_POSTURE(0) {\n";
  for (int i = 0; i < 8; ++i) loops += "For $v" + std::to_string(i) + " = s, w, s, w, s, w, s, w\n";
  loops += "Place @PA($v0) at @ST\n";
  for (int i = 0; i < 8; ++i) loops += "End\n";
  loops += "} End \"l\"\n";
  for (const std::string& input : {recursion, loops}) {
    SourceManager sm;
    diag::DiagnosticEngine diags(sm);
    FileId f = sm.add_file(std::string(ZEBC_SOURCE_DIR) + "/examples/extreme.zbd", input);
    sema::LowerOptions options;
    options.stdlib_dir = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
    ASSERT_NO_THROW(sema::lower_loaded(f, options, sm, diags));
    EXPECT_TRUE(diags.has_errors()) << input.substr(0, 80);
  }
}
