// Robustness: a deterministic mutation test. Inputs derived from every .zbd
// under examples/, tests/frontend/data/ and tests/golden/parse/ (byte flips,
// truncations, token shuffles, duplications and deletions, inserted
// delimiters, splices, random bytes, NUL bytes, invalid UTF-8) plus huge and
// deeply nested inputs go through the parser in-process. For each: no
// exception escapes, every diagnostic's ranges lie inside the file, the AST's
// ids are valid, the renderers run, and the parse terminates (its wall time
// is measured and only an absurd time, i.e. a hang, fails the test).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "frontend/ast/dump.h"
#include "frontend/diagnostics/render.h"
#include "tests/frontend/parse_helpers.h"
#include "tests/support/mutations.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;
using namespace zebc;

namespace {

using namespace zebc::testing::mutations;

constexpr int kShards = 10;
constexpr int kInputsPerShard = 5000;  // 50,000 mutants in all
constexpr double kHangSeconds = 5.0;   // a mutant is < 10 KB: only a hang takes this long

bool inside(SourceRange r, FileId f, std::size_t size) {
  return r.file == f && r.begin <= r.end && r.end <= size;
}

// Parses one input and checks every invariant; returns the wall time.
double check_input(const std::string& input, bool render_all) {
  SourceManager sm;
  diag::DiagnosticEngine diags(sm);
  FileId f = sm.add_file("mutant.zbd", input);
  auto start = std::chrono::steady_clock::now();
  ast::File file;
  EXPECT_NO_THROW(file = parse::parse_file(sm, f, diags));
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::size_t size = input.size();
  for (const auto& d : diags.diagnostics()) {
    if (d.range) {
      EXPECT_TRUE(inside(*d.range, f, size)) << d.message;
    }
    for (const auto& l : d.labels) EXPECT_TRUE(inside(l.range, f, size)) << d.message;
    for (const auto& n : d.notes)
      if (n.range) {
        EXPECT_TRUE(inside(*n.range, f, size)) << d.message;
      }
    for (const auto& x : d.fixits) EXPECT_TRUE(inside(x.range, f, size)) << d.message;
    EXPECT_FALSE(d.message.empty());
    if (render_all) {
      EXPECT_FALSE(diag::render_text(d, sm).empty());
      EXPECT_FALSE(diag::render_json(d, sm).empty());
    }
  }
  EXPECT_LE(diags.error_count(), 50u);
  // AST ids point into the arrays.
  for (const auto& e : file.exprs) {
    EXPECT_TRUE(inside(e.range, f, size));
    std::visit(
        [&](const auto& node) {
          using T = std::decay_t<decltype(node)>;
          if constexpr (std::is_same_v<T, ast::BinaryExpr>) {
            EXPECT_TRUE(file.exprs.contains(node.lhs));
            EXPECT_TRUE(file.exprs.contains(node.rhs));
          } else if constexpr (std::is_same_v<T, ast::SiteExpr> || std::is_same_v<T, ast::BoneVectorExpr>) {
            for (auto a : node.args) EXPECT_TRUE(file.exprs.contains(a));
          }
        },
        e.node);
  }
  for (const auto& s : file.stmts) EXPECT_TRUE(inside(s.range, f, size));
  if (render_all) {
    EXPECT_FALSE(ast::dump_json(file, sm).empty());
  }
  return seconds;
}

class Mutation : public ::testing::TestWithParam<int> {};

}  // namespace

TEST(MutationSeeds, ThereAreSeedsToMutate) { EXPECT_FALSE(seeds({"examples", "tests/frontend/data", "tests/golden/parse"}).empty()); }

TEST_P(Mutation, MutantsNeverCrashHangOrEscapeTheirFile) {
  const auto pool = seeds({"examples", "tests/frontend/data", "tests/golden/parse"});
  ASSERT_FALSE(pool.empty());
  const int shard = GetParam();
  Rng rng{0x5EED0000ull + static_cast<std::uint64_t>(shard)};
  double worst = 0;
  for (int i = 0; i < kInputsPerShard; ++i) {
    std::string input = mutate(pool, rng);
    double t = check_input(input, i % 16 == 0);
    worst = std::max(worst, t);
    ASSERT_LT(t, kHangSeconds) << "input " << i << " of shard " << shard << " looks like a hang";
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "failing input (shard " << shard << ", #" << i << "): " << ::testing::PrintToString(input);
      return;
    }
  }
  RecordProperty("worst_seconds", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(Shards, Mutation, ::testing::Range(0, kShards));

// Huge and pathological inputs. Bounds are generous (a hang, not a slowdown).
TEST(MutationExtremes, DeepNestingAndHugeInputs) {
  const std::string head = "SEQUENCE \"s\" KEY_POSTURE(0) { Place @A at ";
  const std::vector<std::string> inputs = {
      head + std::string(100000, '(') + "1" + std::string(100000, ')') + " } End",
      head + std::string(100000, '<'),
      head + std::string(100000, '[') + std::string(100000, ']'),
      head + std::string(100000, '-') + "1 } End",
      std::string(100000, '{'),
      [] {
        std::string s;
        for (int i = 0; i < 100000; ++i) s += "For $h = s ";
        return s;
      }(),
      [] {
        std::string s = "SEQUENCE \"s\" KEY_POSTURE(0) { Place @A at 1";
        for (int i = 0; i < 100000; ++i) s += "+1";
        return s + " } End";
      }(),
      [] {
        std::string s = "SEQUENCE \"s\" KEY_POSTURE(0) { Place @A at <1,2";
        for (int i = 0; i < 100000; ++i) s += ",1";
        return s + "> } End";
      }(),
      std::string(1 << 20, 'a'),                  // one very long line of one identifier
      std::string(1 << 18, '\0'),                 // NUL bytes
      std::string(1 << 18, '\xff'),               // invalid UTF-8
      "/*" + std::string(1 << 20, '*'),           // a huge unclosed comment
      "\"" + std::string(1 << 20, 'x'),           // a huge unterminated string
      [] {
        std::string s;
        for (int i = 0; i < 20000; ++i) s += "? ";  // error cap
        return s;
      }(),
      [] {
        std::string s;
        for (int i = 0; i < 20000; ++i) s += "SEQUENCE \"x\" KEY_POSTURE(0) { Place @A at @B } End\n";
        return s;  // ~1 MB of valid signs
      }(),
  };
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    double t = check_input(inputs[i], inputs[i].size() < 300000);
    std::printf("extreme input %zu: %zu bytes, %.3f s\n", i, inputs[i].size(), t);
    EXPECT_LT(t, 120.0) << "extreme input " << i;
  }
}
