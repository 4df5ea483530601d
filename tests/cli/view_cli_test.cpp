// `zebc view` end to end (issue 16): the page of a sign holds the data the
// JSON output gives, two files are compared side by side, a JSON output
// without frames or a file with errors gives no page, and the watch server
// recompiles on a save of the file or of a file it USEs, serves the
// diagnostics of a broken file while keeping the last good signer, and
// stops cleanly on Ctrl-C.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"
#include "tests/support/temp_dir.h"
#include "tests/support/watch_process.h"

namespace zebc::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kExamples = std::string(ZEBC_SOURCE_DIR) + "/examples/";

// The data inlined in a page (its text cannot hold "</", written "<\/").
json page_data(const std::string& page) {
  const std::string open = R"(<script type="application/json" id="zebc-data">)";
  const std::size_t begin = page.find(open);
  if (begin == std::string::npos) return nullptr;
  const std::size_t from = begin + open.size(), end = page.find("</script>", from);
  if (end == std::string::npos) return nullptr;
  return json::parse(std::regex_replace(page.substr(from, end - from), std::regex(R"(<\\/)"), "</"));
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(ZebcView, ThePageHoldsTheSignAsTheJsonOutputGivesIt) {
  TempDir dir;
  const RunResult view = run_zebc({"view", kExamples + "immeuble.zbd", "-o", dir / "immeuble.html"});
  ASSERT_EQ(view.exit_code, 0) << view.err;
  const RunResult compile = run_zebc({"compile", kExamples + "immeuble.zbd"});
  ASSERT_EQ(compile.exit_code, 0) << compile.err;
  const std::string page = read_file(dir / "immeuble.html");
  EXPECT_LT(page.size(), 1500000u);  // the issue's bound for [IMMEUBLE]
  const json data = page_data(page), output = json::parse(compile.out);
  ASSERT_TRUE(data.is_object());
  ASSERT_EQ(data["views"].size(), 1u);
  const json& sign = data["views"][0]["signs"][0];
  const json& expected = output["signs"][0];
  EXPECT_EQ(sign["name"], expected["name"]);
  EXPECT_EQ(sign["duration_s"], expected["duration"]["seconds"]);
  ASSERT_EQ(sign["key_postures"].size(), expected["key_postures"].size());
  for (std::size_t k = 0; k < sign["key_postures"].size(); ++k) {
    EXPECT_EQ(sign["key_postures"][k]["start_s"], expected["key_postures"][k]["time"]["start_s"]);
    EXPECT_EQ(sign["key_postures"][k]["ik_score"], expected["key_postures"][k]["ik_score"]);
    EXPECT_EQ(sign["key_postures"][k]["constraints"].size(), expected["key_postures"][k]["constraints"].size());
  }
  EXPECT_EQ(page.find("http://"), page.find("http://www.w3.org"));  // nothing to fetch but XML namespaces
}

TEST(ZebcView, TwoFilesAreComparedAndAJsonOutputNeedsItsFrames) {
  TempDir dir;
  ASSERT_EQ(run_zebc({"compile", kExamples + "voiture.zbd", "--frames", "-o", dir / "voiture.json"}).exit_code, 0);
  ASSERT_EQ(run_zebc({"compile", kExamples + "voiture.zbd", "-o", dir / "bare.json"}).exit_code, 0);
  const RunResult both = run_zebc({"view", "--compare", kExamples + "voiture.zbd", dir / "voiture.json", "-o", dir / "c.html"});
  ASSERT_EQ(both.exit_code, 0) << both.err;
  const json data = page_data(read_file(dir / "c.html"));
  ASSERT_EQ(data["views"].size(), 2u);
  // The same sign from its source and from its JSON output: the same motion.
  const json &a = data["views"][0]["signs"][0], &b = data["views"][1]["signs"][0];
  EXPECT_EQ(a["times"], b["times"]);
  ASSERT_EQ(a["rotations"].size(), b["rotations"].size());
  for (std::size_t i = 0; i < a["rotations"].size(); ++i)
    for (std::size_t k = 0; k < a["rotations"][i].size(); ++k)
      EXPECT_NEAR(a["rotations"][i][k].get<double>(), b["rotations"][i][k].get<double>(), 2e-5);
  const RunResult bare = run_zebc({"view", dir / "bare.json", "-o", dir / "bare.html"});
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_NE(bare.err.find("--frames"), std::string::npos) << bare.err;
  EXPECT_FALSE(fs::exists(dir / "bare.html"));
}

TEST(ZebcView, AFileWithErrorsGivesItsDiagnosticsAndNoPage) {
  TempDir dir;
  write(dir.path() / "broken.zbd", "SEQUENCE [BROKEN] {\n  KEY_POSTURE(1) {\n");
  const RunResult r = run_zebc({"view", dir / "broken.zbd", "-o", dir / "broken.html"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("error[Z0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "broken.html"));
  write(dir.path() / "other.json", "[1, 2]");
  const RunResult other = run_zebc({"view", dir / "other.json", "-o", dir / "other.html"});
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("not a `zebc compile --frames` JSON output"), std::string::npos) << other.err;
  EXPECT_FALSE(fs::exists(dir / "other.html"));
  EXPECT_EQ(run_zebc({"view", "--compare", kExamples + "voiture.zbd"}).exit_code, 2);
  EXPECT_EQ(run_zebc({"view", "--watch", kExamples + "voiture.zbd", "-o", dir / "x.html"}).exit_code, 2);
  EXPECT_EQ(run_zebc({"view", "--watch", kExamples + "voiture.zbd", "--port", "http"}).exit_code, 2);
}

// GET `path` from the server; null when it does not answer.
json get_json(int port, const std::string& path) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(30, 0);
  const auto res = client.Get(path.c_str());
  if (!res || res->status != 200) return nullptr;
  return json::parse(res->body);
}

// Waits for the server's generation to reach `generation`; its state.
json wait_generation(int port, int generation) {
  json state;
  for (int i = 0; i < 600; ++i) {
    state = get_json(port, "/state");
    if (state.is_object() && state["generation"].get<int>() >= generation) return state;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return state;
}

TEST(ZebcViewWatch, RecompilesOnSaveServesTheErrorsAndKeepsTheLastGoodSigner) {
  TempDir dir;
  fs::create_directories(dir.path() / "lib");
  fs::copy_file(kExamples + "lib/gestes.zbd", dir.path() / "lib/gestes.zbd");
  const std::string sign = read_file(kExamples + "merci.zbd");
  write(dir.path() / "merci.zbd", sign);
  WatchProcess server(dir / "merci.zbd");
  ASSERT_GT(server.port(), 0) << server.output();
  EXPECT_EQ(wait_generation(server.port(), 1)["status"], "ok");
  httplib::Client client("127.0.0.1", server.port());
  const auto page = client.Get("/");
  ASSERT_TRUE(page && page->status == 200);
  EXPECT_EQ(page_data(page->body)["watch"]["generation"], 1);

  write(dir.path() / "merci.zbd", "garbage ((\n" + sign);
  EXPECT_EQ(wait_generation(server.port(), 2)["status"], "error");
  const json broken = get_json(server.port(), "/data.json");
  ASSERT_TRUE(broken.is_object());
  EXPECT_EQ(broken["watch"]["errors"][0]["code"], "Z0101");
  EXPECT_EQ(broken["watch"]["errors"][0]["location"], dir / "merci.zbd" + ":1:1");
  EXPECT_EQ(broken["views"].size(), 1u);  // the last good signer stays

  write(dir.path() / "merci.zbd", sign);
  EXPECT_EQ(wait_generation(server.port(), 3)["status"], "ok");
  // A file the sign USEs is watched too.
  std::ofstream(dir.path() / "lib/gestes.zbd", std::ios::app) << "\n// saved again\n";
  EXPECT_EQ(wait_generation(server.port(), 4)["generation"], 4);

  EXPECT_EQ(server.interrupt(), 0);
  EXPECT_NE(server.output().find("stopped"), std::string::npos) << server.output();
}

}  // namespace
}  // namespace zebc::testing
