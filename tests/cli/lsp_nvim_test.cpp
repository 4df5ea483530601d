// Neovim as a real client of `zebc lsp`: tests/nvim/lsp_client.lua, run
// headless, starts the server as docs/editors.md says to (Neovim 0.7's
// vim.lsp.start_client) and checks a diagnostic's line, column and code,
// two hovers, a jump to a macro's definition in a USEd file and
// formatting. Neovim is installed by scripts/install-deps.sh; without it
// the test fails and says so.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "tests/cli/lsp_test_client.h"

namespace {

namespace lsp = zebc::testing::lsp;
using zebc::testing::read_file;
using zebc::testing::shell_quote;

TEST(LspNeovim, DiagnosticsHoversDefinitionAndFormattingInNeovim) {
  ASSERT_EQ(std::system("command -v nvim >/dev/null 2>&1"), 0)
      << "nvim is not installed: run scripts/install-deps.sh (Debian's `neovim` package)";
  zebc::testing::TempDir dir;
  const std::string canonical = read_file(lsp::source_dir() + "/tests/data/lsp/greeting.zbd");
  const std::string messy = lsp::replace_all(lsp::replace_all(canonical, "Place ", "place "), "\n  ", "\n ");
  std::ofstream(dir / "messy.zbd", std::ios::binary) << messy;
  const auto fmt = zebc::testing::run_zebc({"fmt", dir / "messy.zbd"});
  ASSERT_EQ(fmt.exit_code, 0) << fmt.err;
  std::ofstream(dir / "expected.zbd", std::ios::binary) << fmt.out;

  const std::string log = dir / "nvim.log";
  const std::string cmd = "cd " + shell_quote(lsp::source_dir()) + " && ZEBC_BINARY=" + shell_quote(ZEBC_BINARY) +
                          " ZEBC_SOURCE_DIR=" + shell_quote(lsp::source_dir()) +
                          " ZEBC_LSP_MESSY=" + shell_quote(dir / "messy.zbd") +
                          " ZEBC_LSP_EXPECTED=" + shell_quote(dir / "expected.zbd") +
                          " timeout -s KILL 300 nvim --headless --clean -n -c 'luafile tests/nvim/lsp_client.lua'"
                          " </dev/null >" + shell_quote(log) + " 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file(log);
  EXPECT_NE(read_file(log).find("lsp_client.lua: 0 failure(s)"), std::string::npos) << read_file(log);
}

}  // namespace
