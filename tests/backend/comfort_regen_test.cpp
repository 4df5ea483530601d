// `stdlib/comfort.json` is what `zebc comfort-fit` makes of the shared CMU
// takes, byte for byte; and the command line around it behaves.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "backend/comfort/comfort_json.h"
#include "backend/comfort/fit_takes.h"
#include "backend/skeleton/load.h"
#include "tests/support/process.h"

namespace zebc::comfort {
namespace {

namespace fs = std::filesystem;
using zebc::testing::read_file;
using zebc::testing::run_zebc;

const fs::path kData = fs::path(ZEBC_SHARED_DIR) / "data/mocap/cmu-iclone";
const fs::path kCommitted = fs::path(ZEBC_SOURCE_DIR) / "stdlib/comfort.json";

TEST(ComfortRegeneration, TheCommittedModelIsWhatTheFitMakesOfTheSharedTakes) {
  if (!fs::is_directory(kData))
    GTEST_SKIP() << "no CMU motion capture folder " << kData << " (set -DZEBC_SHARED_DIR=...; README, \"Data\")";
  const std::string committed = read_file(kCommitted);
  ASSERT_FALSE(committed.empty()) << kCommitted;
  const fs::path out = fs::temp_directory_path() / ("zebc-comfort-" + std::to_string(::getpid()) + ".json");
  auto r = run_zebc({"comfort-fit", kData.string(), "-o", out.string(), "--stdlib",
                     (fs::path(ZEBC_SOURCE_DIR) / "stdlib").string()},
                    600);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string regenerated = read_file(out);
  fs::remove(out);
  // Byte for byte (on a mismatch, run `zebc comfort-fit ../shared/data/mocap/cmu-iclone -o stdlib/comfort.json`
  // and review the difference).
  ASSERT_EQ(regenerated.size(), committed.size());
  EXPECT_TRUE(regenerated == committed);
  // The provenance says what went in.
  const ComfortModel model = read_comfort_json(committed);
  const Provenance& p = model.provenance;
  EXPECT_EQ(p.takes.size(), 61u);
  std::size_t frames = 0, dropped = 0;
  for (const auto& t : p.takes) {
    frames += t.frames;
    dropped += t.t_pose_dropped ? 1 : 0;
    EXPECT_EQ(t.used + (t.t_pose_dropped ? 1 : 0), t.frames) << t.file;
  }
  EXPECT_EQ(frames, 26468u);
  EXPECT_EQ(p.frames, frames - dropped);
  EXPECT_GT(dropped, 0u);
  EXPECT_EQ(p.bandwidth_rule, "silverman");
}

TEST(ComfortCli, FitRefusesAFolderWithoutTakes) {
  const fs::path empty = fs::temp_directory_path() / ("zebc-empty-" + std::to_string(::getpid()));
  fs::create_directories(empty);
  auto r = run_zebc({"comfort-fit", empty.string(), "-o", (empty / "c.json").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no .bvh take"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(empty / "c.json"));
  // A malformed take is reported with its line.
  {
    std::ofstream bad(empty / "a.bvh");
    bad << "HIERARCHY\nROOT A\n{\n  OFFSET 0 0\n}\n";
  }
  r = run_zebc({"comfort-fit", empty.string(), "-o", (empty / "c.json").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("a.bvh:5: error: expected a number"), std::string::npos) << r.err;
  r = run_zebc({"comfort-fit", empty.string()});
  EXPECT_EQ(r.exit_code, 2);
  fs::remove_all(empty);
}

TEST(ComfortCli, PlotWritesOneFigurePerJointGroup) {
  const fs::path dir = fs::temp_directory_path() / ("zebc-plots-" + std::to_string(::getpid()));
  auto r = run_zebc({"comfort-plot", kCommitted.string(), "-o", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* g : {"belly", "waist", "thorax", "clavicle", "shoulder", "elbow"}) {
    const std::string svg = read_file(dir / (std::string("comfort_") + g + ".svg"));
    EXPECT_EQ(svg.rfind("<svg ", 0), 0u) << g;
    EXPECT_NE(svg.find("angle (degrees)"), std::string::npos) << g;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << g;
  }
  // The shoulder figure has a panel per DOF and side.
  const std::string shoulder = read_file(dir / "comfort_shoulder.svg");
  for (const char* dof : {"shoulder_l.rotation", "shoulder_r.rotation", "shoulder_l.elevation", "shoulder_r.antepulsion"})
    EXPECT_NE(shoulder.find(dof), std::string::npos) << dof;
  fs::remove_all(dir);
  r = run_zebc({"comfort-plot", "/nonexistent/comfort.json", "-o", dir.string()});
  EXPECT_EQ(r.exit_code, 2);
  const fs::path junk = fs::temp_directory_path() / ("zebc-junk-" + std::to_string(::getpid()) + ".json");
  { std::ofstream(junk) << "{\"format\": \"zebc-comfort\"}"; }
  r = run_zebc({"comfort-plot", junk.string(), "-o", dir.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("format_version"), std::string::npos) << r.err;
  fs::remove(junk);
}

}  // namespace
}  // namespace zebc::comfort
