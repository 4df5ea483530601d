// The viewer's pages in a real browser (issue 16): Debian's Chromium,
// headless, driven by playwright-core (tests/js/view_check.mjs), opens the
// page from file:// with every network request aborted and recorded, and
// the test asserts that it rendered (screenshots not blank, different at
// two key postures), that the page's own state reports the sign, duration
// and key postures the JSON output gives, that nothing failed; and that the
// `--watch` page follows the file through an edit, a syntax error and its
// fix, keeping the camera and the time.
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/js_client.h"
#include "tests/support/temp_dir.h"
#include "tests/support/watch_process.h"

namespace zebc::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kExamples = std::string(ZEBC_SOURCE_DIR) + "/examples/";

// view_check.mjs's report on PAGE (a file or a URL); null after a test
// failure when it could not run.
json browser_report(const std::string& page, const std::string& options = "") {
  const fs::path work = install_js_clients();
  if (work.empty()) return nullptr;
  if (!fs::exists("/usr/bin/chromium")) {
    ADD_FAILURE() << "Debian's chromium is not installed (scripts/install-deps.sh installs it)";
    return nullptr;
  }
  const std::string out = (work / fmt::format("view-{}.json", ::getpid())).string();
  const int code = run_shell(fmt::format("cd {} && timeout 300 node view_check.mjs {} {} >{} 2>{}.err",
                                         shell_quote(work.string()), options, shell_quote(page), shell_quote(out),
                                         shell_quote(out)));
  const std::string text = read_file(out);
  EXPECT_EQ(code, 0) << text << read_file(out + ".err");
  if (code != 0) return nullptr;
  return json::parse(text);
}

// No console error, uncaught error or failed request; `network` lines
// (Chromium's own "Failed to load resource") allowed only when asked.
void expect_clean(const json& report, bool network_allowed = false) {
  for (const json& e : report["errors"])
    EXPECT_TRUE(network_allowed && e["type"] == "network") << e.dump();
  EXPECT_TRUE(report["failed_requests"].empty()) << report["failed_requests"].dump();
  EXPECT_FALSE(report.contains("check_error")) << report["check_error"];
}

TEST(ZebcViewBrowser, ThePageRendersOfflineAndReportsTheSignOfTheJsonOutput) {
  TempDir dir;
  ASSERT_EQ(run_zebc({"compile", kExamples + "immeuble.zbd", "--format", "all", "-o", dir / "immeuble"}).exit_code, 0);
  const json report = browser_report(dir / "immeuble.html");
  ASSERT_TRUE(report.is_object());
  expect_clean(report);
  const json& state = report["state"];
  const json output = json::parse(read_file(dir / "immeuble.json"));
  const json& sign = output["signs"][0];
  EXPECT_EQ(state["ready"], true);
  EXPECT_EQ(state["sign"], sign["name"]);
  EXPECT_EQ(state["signs"], json::array({sign["name"]}));
  EXPECT_DOUBLE_EQ(state["duration_s"].get<double>(), sign["duration"]["seconds"].get<double>());
  ASSERT_EQ(state["key_postures"].size(), sign["key_postures"].size());
  for (std::size_t k = 0; k < sign["key_postures"].size(); ++k) {
    EXPECT_EQ(state["key_postures"][k]["number"], k + 1);
    EXPECT_DOUBLE_EQ(state["key_postures"][k]["start_s"].get<double>(),
                     sign["key_postures"][k]["time"]["start_s"].get<double>());
  }
  EXPECT_EQ(state["views"], 1);
  EXPECT_EQ(state["status"], "ok");
  const json& shots = report["screenshots"];
  EXPECT_EQ(shots["first"]["blank"], false);
  EXPECT_EQ(shots["last"]["blank"], false);
  // The two key postures differ on screen by more than noise: 1 % of the pixels.
  EXPECT_GT(shots["differing_pixels"].get<double>(), 0.01 * shots["pixels"].get<double>()) << shots.dump();
}

TEST(ZebcViewBrowser, TwoSignersAreComparedAndASignPickerListsAFilesSigns) {
  TempDir dir;
  ASSERT_EQ(run_zebc({"view", kExamples + "voiture.zbd", kExamples + "immeuble.zbd", "-o", dir / "c.html"}).exit_code, 0);
  const json compared = browser_report(dir / "c.html");
  ASSERT_TRUE(compared.is_object());
  expect_clean(compared);
  EXPECT_EQ(compared["state"]["views"], 2);
  // One file, two signs.
  std::ofstream(dir.path() / "two.zbd") << read_file(kExamples + "immeuble.zbd") << "\n"
                                        << read_file(kExamples + "voiture.zbd");
  const RunResult two = run_zebc({"view", dir / "two.zbd", "-o", dir / "two.html"});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const json picked = browser_report(dir / "two.html");
  ASSERT_TRUE(picked.is_object());
  expect_clean(picked);
  EXPECT_EQ(picked["state"]["signs"], json::array({"immeuble", "voiture"}));
}

TEST(ZebcViewBrowser, TheWatchPageFollowsAnEditAnErrorAndItsFix) {
  TempDir dir;
  fs::create_directories(dir.path() / "lib");
  fs::copy_file(kExamples + "lib/gestes.zbd", dir.path() / "lib/gestes.zbd");
  const std::string sign = read_file(kExamples + "merci.zbd");
  std::ofstream(dir.path() / "merci.zbd") << sign;
  std::ofstream(dir.path() / "good.zbd") << sign;
  std::ofstream(dir.path() / "broken.zbd") << "garbage ((\n" << sign;
  WatchProcess server(dir / "merci.zbd");
  ASSERT_GT(server.port(), 0) << server.output();
  const std::string target = dir / "merci.zbd";
  const json report = browser_report(
      fmt::format("http://127.0.0.1:{}/", server.port()),
      fmt::format("--edit {0}={1} --edit {0}={2} --edit {0}={1}", shell_quote(target), shell_quote(dir / "good.zbd"),
                  shell_quote(dir / "broken.zbd")));
  ASSERT_TRUE(report.is_object());
  expect_clean(report);
  ASSERT_EQ(report["edits"].size(), 3u);
  const json &saved = report["edits"][0], &broken = report["edits"][1], &fixed = report["edits"][2];
  for (const json* e : {&saved, &broken, &fixed}) {
    EXPECT_EQ((*e)["reached"], true) << e->dump();
    EXPECT_EQ((*e)["after"]["camera"], (*e)["before"]["camera"]) << e->dump();    // the camera kept
    EXPECT_EQ((*e)["after"]["time_s"], (*e)["before"]["time_s"]) << e->dump();    // and the time
    EXPECT_EQ((*e)["after"]["views"], 1) << e->dump();                              // the signer kept
  }
  EXPECT_EQ(saved["after"]["status"], "ok");
  EXPECT_TRUE(saved["after"]["banner"].is_null());
  EXPECT_EQ(broken["after"]["status"], "error");
  ASSERT_FALSE(broken["after"]["diagnostics"].empty());
  EXPECT_EQ(broken["after"]["diagnostics"][0]["code"], "Z0101");
  EXPECT_NE(broken["after"]["banner"].get<std::string>().find("Z0101"), std::string::npos) << broken.dump();
  EXPECT_EQ(fixed["after"]["status"], "ok");
  EXPECT_TRUE(fixed["after"]["banner"].is_null());
  EXPECT_EQ(server.interrupt(), 0);
}

}  // namespace
}  // namespace zebc::testing
