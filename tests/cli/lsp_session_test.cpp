// `zebc lsp` golden sessions: tests/data/lsp/NAME.session.jsonl holds the
// client's messages, one a line, and NAME.expected.jsonl the server's
// answers and notifications, one a line, byte for byte (the server writes
// compact JSON with sorted keys). Each session runs with `--no-solve`, so
// that the server answers exactly in order. Placeholders stand for what
// differs between machines (lsp_test_client.h); regenerate the goldens
// with ZEBC_UPDATE_GOLDEN=1 and review the diff.
//
//   documents   diagnostics on open and on each incremental change (UTF-16
//               ranges after `é` and `𝄞`), related information in a USEd
//               file, quick fixes, a full-text change, close
//   navigation  hovers, definitions (a USEd file, the stdlib, a USE path),
//               references, the outline, signature help, completions after
//               `[` and `$`, formatting a canonical file
//   rename      prepareRename, renaming an alias, a DEP, a macro parameter,
//               and the refusals
//   formatting  a messy file, a file with syntax errors
#include <gtest/gtest.h>

#include <sstream>

#include "tests/cli/lsp_test_client.h"
#include "tests/support/golden.h"

namespace {

namespace lsp = zebc::testing::lsp;
using zebc::testing::read_file;

class LspSession : public ::testing::TestWithParam<std::string> {};

std::vector<std::string> sessions() {
  std::vector<std::string> out;
  for (const std::string& stem : zebc::testing::golden_stems("tests/data/lsp", ".jsonl"))
    if (stem.size() > 8 && stem.substr(stem.size() - 8) == ".session") out.push_back(stem.substr(0, stem.size() - 8));
  return out;
}

TEST_P(LspSession, AnswersAsTheGolden) {
  const std::string dir = lsp::source_dir() + "/tests/data/lsp/";
  std::istringstream lines(read_file(dir + GetParam() + ".session.jsonl"));
  std::string input;
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) input += lsp::frame(lsp::fill_placeholders(line));
  const auto r = lsp::run_session(input, {"--stdlib", lsp::source_dir() + "/stdlib"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::string actual;
  for (const std::string& body : lsp::unframe(r.out)) actual += lsp::with_placeholders(body) + "\n";
  zebc::testing::compare_or_update_golden(dir + GetParam() + ".expected.jsonl", actual);
}

INSTANTIATE_TEST_SUITE_P(Goldens, LspSession,
                         ::testing::ValuesIn(sessions()),
                         zebc::testing::golden_test_name);

}  // namespace
