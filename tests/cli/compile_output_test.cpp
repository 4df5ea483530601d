// `zebc compile` end to end (issue 7): every example compiles to JSON and
// SVG, the JSON validates against docs/output.schema.json, outputs are the
// same bytes for any --jobs, and no failure leaves a file behind.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/json_schema.h"
#include "tests/support/temp_dir.h"
#include "tests/support/process.h"

namespace fs = std::filesystem;
using nlohmann::json;
using zebc::testing::read_file;
using zebc::testing::TempDir;
using zebc::testing::run_zebc;
using zebc::testing::validate_json;

namespace {

const std::string kSchema = std::string(ZEBC_SOURCE_DIR) + "/docs/output.schema.json";

// A fresh empty directory, removed with its contents at the end of the test.
std::vector<fs::path> examples() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(ZEBC_SOURCE_DIR) / "examples"))
    if (e.path().extension() == ".zbd") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

json immeuble_json() {
  fs::current_path(ZEBC_SOURCE_DIR);
  auto r = run_zebc({"compile", "--stdlib", "stdlib", "examples/immeuble.zbd"}, 300);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

const json* constraint_on(const json& key_posture, const std::string& subject, const std::string& scope) {
  for (const json& c : key_posture["constraints"])
    if (c["subject"] == subject && c["scope"] == scope && c["kind"] == "place") return &c;
  return nullptr;
}

}  // namespace

TEST(ZebcCompile, EveryExampleCompilesToJsonAndSvgAndTheJsonValidates) {
  fs::current_path(ZEBC_SOURCE_DIR);
  TempDir out;
  const auto files = examples();
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& f : files) {
    const std::string prefix = out / f.stem().string();
    auto r = run_zebc({"compile", f.string(), "--format", "all", "-o", prefix}, 600);
    ASSERT_EQ(r.exit_code, 0) << f << "\n" << r.err;
    ASSERT_TRUE(fs::is_regular_file(prefix + ".json")) << f;
    ASSERT_TRUE(fs::is_regular_file(prefix + ".svg")) << f;
    ASSERT_TRUE(fs::is_regular_file(prefix + ".bvh")) << f;
    EXPECT_EQ(read_file(prefix + ".bvh").rfind("HIERARCHY\nROOT ", 0), 0u) << f;
    ASSERT_TRUE(fs::is_regular_file(prefix + ".gltf")) << f;
    EXPECT_EQ(json::parse(read_file(prefix + ".gltf"))["asset"]["version"], "2.0") << f;
    ASSERT_TRUE(fs::is_regular_file(prefix + ".html")) << f;
    EXPECT_EQ(read_file(prefix + ".html").rfind("<!DOCTYPE html>", 0), 0u) << f;
    const std::string document = read_file(prefix + ".json");
    auto [status, messages] = validate_json(kSchema, document);
    EXPECT_EQ(status, 0) << f << "\n" << messages;
    const json j = json::parse(document);
    EXPECT_GE(j["signs"].size(), 1u) << f;
    const std::string svg = read_file(prefix + ".svg");
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << f;
    EXPECT_NE(svg.find("</svg>\n"), std::string::npos) << f;
    for (const json& s : j["signs"])
      EXPECT_NE(svg.find(">[" + s["name"].get<std::string>() + "]</tspan>"), std::string::npos) << f << s["name"];
  }
  // Nothing else was left in the folder (no temporary file).
  EXPECT_EQ(out.entries(), 5 * files.size());
}

TEST(ZebcCompile, TheSchemaRejectsAMalformedOutput) {
  json j = immeuble_json();
  j["signs"][0]["key_postures"][0]["constraints"][0]["residual_unit"] = "inch";
  j["signs"][0]["key_postures"][1].erase("dofs");
  auto [status, messages] = validate_json(kSchema, j.dump());
  EXPECT_EQ(status, 1);
  EXPECT_NE(messages.find("inch"), std::string::npos) << messages;
  EXPECT_NE(messages.find("dofs"), std::string::npos) << messages;
}

TEST(ZebcCompile, ImmeubleJsonHasTimesDofsJointsSitesAndConstraints) {
  const json j = immeuble_json();
  EXPECT_EQ(j["format"], "zebc-output");
  EXPECT_FALSE(j["solver"].contains("jobs"));
  EXPECT_EQ(j["solver"]["seed"], 1);
  EXPECT_EQ(j["skeleton"]["name"], "lsf-signer-thesis");
  ASSERT_EQ(j["signs"].size(), 1u);
  const json& sign = j["signs"][0];
  EXPECT_EQ(sign["name"], "immeuble");
  // KEY_POSTURE(0) TRANSITION(10) KEY_POSTURE(5), 0.04 s a unit.
  EXPECT_EQ(sign["duration"]["units"], 15.0);
  EXPECT_NEAR(sign["duration"]["seconds"].get<double>(), 0.6, 1e-9);
  ASSERT_EQ(sign["key_postures"].size(), 2u);
  const json& first = sign["key_postures"][0];
  const json& second = sign["key_postures"][1];
  EXPECT_EQ(first["time"]["start"], 0.0);
  EXPECT_EQ(second["time"]["start"], 10.0);
  EXPECT_NEAR(second["time"]["start_s"].get<double>(), 0.4, 1e-9);
  EXPECT_NEAR(second["time"]["duration_s"].get<double>(), 0.2, 1e-9);
  // The dependencies with their values: height = large = 2 units.
  bool height = false;
  for (const json& d : sign["dependencies"])
    if (d["name"] == "height") {
      height = true;
      EXPECT_EQ(d["value"], 2.0);
      EXPECT_EQ(d["source"], "default");
      EXPECT_EQ(d["expression"], "large");
    }
  EXPECT_TRUE(height);

  for (const json* k : {&first, &second}) {
    EXPECT_EQ((*k)["dofs"].size(), j["skeleton"]["dofs"].get<std::size_t>());
    EXPECT_EQ((*k)["joints"].size(), j["skeleton"]["bones"].get<std::size_t>());
    EXPECT_TRUE((*k)["joints"].contains("wrist_r"));
    for (const char* site : {"T_TIP(r)", "T_TIP(l)"}) EXPECT_TRUE((*k)["sites"].contains(site)) << site;
    for (const json& c : (*k)["constraints"]) {
      const std::string range = c["range"].is_string() ? c["range"].get<std::string>() : "";
      EXPECT_TRUE(range.rfind("examples/immeuble.zbd:", 0) == 0 || range.rfind("<stdlib>/", 0) == 0) << c.dump();
      if (c["kind"] != "place") continue;
      // A Place constraint's value is its site's position, its residual the
      // distance to its target (both in cm).
      const std::string site = c["subject"].get<std::string>().substr(1);
      ASSERT_TRUE((*k)["sites"].contains(site)) << site;
      EXPECT_EQ(c["value"], (*k)["sites"][site]);
      double d2 = 0;
      for (int i = 0; i < 3; ++i) {
        const double d = c["value"][i].get<double>() - c["target"][i].get<double>();
        d2 += d * d;
      }
      EXPECT_NEAR(std::sqrt(d2), c["residual"].get<double>(), 1e-4) << c.dump();
    }
  }
}

// The check: both hands rise between the two key postures (the
// thumb tips' targets go up by [height] = large = 2 units = 14 cm).
TEST(ZebcCompile, ImmeubleHandsRiseBetweenTheKeyPostures) {
  const json j = immeuble_json();
  const json& kps = j["signs"][0]["key_postures"];
  for (const char* site : {"@T_TIP(r)", "@T_TIP(l)"}) {
    const json* before = constraint_on(kps[0], site, "here");
    const json* after = constraint_on(kps[1], site, "here");
    ASSERT_TRUE(before && after) << site;
    const double target_rise = (*after)["target"][1].get<double>() - (*before)["target"][1].get<double>();
    EXPECT_GT(target_rise, 10.0) << site;
    const double rise = (*after)["value"][1].get<double>() - (*before)["value"][1].get<double>();
    EXPECT_GT(rise, 7.0) << site;
  }
}

TEST(ZebcCompile, OutputsAreTheSameBytesForAnyNumberOfJobs) {
  fs::current_path(ZEBC_SOURCE_DIR);
  TempDir out;
  auto one = run_zebc({"compile", "examples/immeuble.zbd", "--jobs", "1", "--format", "all", "-o", out / "one"}, 300);
  auto two = run_zebc({"compile", "examples/immeuble.zbd", "--jobs", "2", "--format", "all", "-o", out / "two"}, 300);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(read_file(out / "one.json"), read_file(out / "two.json"));
  EXPECT_EQ(read_file(out / "one.svg"), read_file(out / "two.svg"));
  EXPECT_EQ(read_file(out / "one.bvh"), read_file(out / "two.bvh"));
  EXPECT_EQ(read_file(out / "one.gltf"), read_file(out / "two.gltf"));
  // And stdout gets the same document as the file.
  auto stdout_run = run_zebc({"compile", "examples/immeuble.zbd", "--jobs", "2"}, 300);
  EXPECT_EQ(stdout_run.out, read_file(out / "one.json"));
}

TEST(ZebcCompile, ADirectoryAsTheOutputIsAnErrorAndWritesNothing) {
  fs::current_path(ZEBC_SOURCE_DIR);
  TempDir out;
  for (const char* format : {"json", "svg", "all"}) {
    auto r = run_zebc({"compile", "examples/immeuble.zbd", "--format", format, "-o", out.path().string()});
    EXPECT_EQ(r.exit_code, 2) << format;
    EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_EQ(out.entries(), 0u);
}

TEST(ZebcCompile, AnUnwritablePathIsAnErrorAndWritesNothing) {
  fs::current_path(ZEBC_SOURCE_DIR);
  TempDir out;
  std::ofstream(out / "plain") << "a file, not a folder";
  for (const std::string& target : {out / "no/such/dir/x.json", out / "plain/x.json", std::string("/proc/zebc-x.json")}) {
    auto r = run_zebc({"compile", "examples/immeuble.zbd", "-o", target});
    EXPECT_EQ(r.exit_code, 2) << target;
    EXPECT_NE(r.err.find("zebc compile: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(target), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(target)) << target;
  }
  EXPECT_EQ(out.entries(), 1u);  // only `plain`
  for (const auto& e : fs::directory_iterator("/proc"))
    EXPECT_EQ(e.path().filename().string().find("zebc-x.json"), std::string::npos);
}

TEST(ZebcCompile, InputErrorsWriteNoOutputAtAll) {
  fs::current_path(ZEBC_SOURCE_DIR);
  TempDir out;
  auto files = run_zebc({"compile", "tests/golden/check/cycle_self.zbd", "--format", "all", "-o", out / "x"});
  EXPECT_EQ(files.exit_code, 1);
  EXPECT_NE(files.err.find("error["), std::string::npos) << files.err;
  EXPECT_EQ(out.entries(), 0u);
  auto piped = run_zebc({"compile", "tests/golden/check/cycle_self.zbd"});
  EXPECT_EQ(piped.exit_code, 1);
  EXPECT_EQ(piped.out, "");
  // A missing input is an I/O failure.
  auto missing = run_zebc({"compile", "no/such.zbd", "-o", out / "y.json"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(out.entries(), 0u);
}

TEST(ZebcCompile, UsageErrors) {
  fs::current_path(ZEBC_SOURCE_DIR);
  auto png = run_zebc({"compile", "examples/immeuble.zbd", "--format", "png"});
  EXPECT_EQ(png.exit_code, 2);
  EXPECT_NE(png.err.find("unknown --format `png` (expected json, svg, bvh, gltf, glb, html or all)"), std::string::npos) << png.err;
  auto all = run_zebc({"compile", "examples/immeuble.zbd", "--format", "all"});
  EXPECT_EQ(all.exit_code, 2);
  EXPECT_NE(all.err.find("-o"), std::string::npos);
  EXPECT_EQ(run_zebc({"compile", "examples/immeuble.zbd", "--time-unit", "-1"}).exit_code, 2);
}

TEST(ZebcCompile, SvgSheetShowsEveryKeyPostureWithFrontAndSideViewsAndTimes) {
  fs::current_path(ZEBC_SOURCE_DIR);
  auto r = run_zebc({"compile", "examples/immeuble.zbd", "--format", "svg"}, 300);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string& svg = r.out;
  auto count = [&](const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(needle); at != std::string::npos; at = svg.find(needle, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<g class=\"key-posture\">"), 2u);
  // Per key posture: the whole body and the hands' close-up, each seen from
  // the front and from the side.
  EXPECT_EQ(count("<g class=\"view front\">"), 4u);
  EXPECT_EQ(count("<g class=\"view side\">"), 4u);
  EXPECT_EQ(count(">hands, front</text>"), 2u);
  EXPECT_NE(svg.find(">[immeuble]</tspan>"), std::string::npos);
  EXPECT_NE(svg.find("t = 0.00 s"), std::string::npos);
  EXPECT_NE(svg.find("t = 0.40 s, holds 0.20 s"), std::string::npos);
  // Both sides drawn in their colours, and a head.
  EXPECT_NE(svg.find("stroke=\"#1f5fbf\""), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#d9730d\""), std::string::npos);
  EXPECT_NE(svg.find("<circle"), std::string::npos);
}

TEST(ZebcCompile, UnmetConstraintsAreRedWithTheirScore) {
  TempDir dir;
  const std::string file = dir / "far.zbd";
  std::ofstream(file) << "SEQUENCE \"far\"\n  KEY_POSTURE(1) {\n    HERE:\n"
                         "      Place @T_TIP(s) at @ABST + <FWD | 30>\n  }\nEnd \"far\"\n";
  auto r = run_zebc({"compile", file, "--format", "svg"}, 300);
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  EXPECT_NE(r.out.find("unmet: "), std::string::npos);
  EXPECT_NE(r.out.find("fill=\"#d62728\">T_TIP(r) 0."), std::string::npos) << r.out.substr(0, 4000);
}

namespace {

std::uint32_t u32_at(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(bytes.at(at + static_cast<std::size_t>(k)));
  return v;
}

std::string base64_decoded(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    if (c == '=') break;
    bits = (bits << 6) | static_cast<std::uint32_t>(alphabet.find(c));
    if ((count += 6) >= 8) out.push_back(static_cast<char>((bits >> (count -= 8)) & 0xff));
  }
  return out;
}

}  // namespace

// The .glb is the .gltf's document in GLB's container: the header's magic,
// version and length, a JSON chunk holding the same document but for the
// buffer's URI, and a BIN chunk holding the bytes the .gltf embeds.
TEST(ZebcCompile, GlbIsTheGltfInItsBinaryContainer) {
  fs::current_path(ZEBC_SOURCE_DIR);
  TempDir out;
  for (const char* format : {"gltf", "glb"}) {
    auto r = run_zebc({"compile", "examples/immeuble.zbd", "--format", format, "-o", out / (std::string("x.") + format)}, 300);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const json gltf = json::parse(read_file(out / "x.gltf"));
  const std::string glb = read_file(out / "x.glb");
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_EQ(u32_at(glb, 4), 2u);
  EXPECT_EQ(u32_at(glb, 8), glb.size());
  const std::uint32_t json_length = u32_at(glb, 12);
  EXPECT_EQ(glb.substr(16, 4), "JSON");
  EXPECT_EQ(json_length % 4, 0u);
  json inner = json::parse(glb.substr(20, json_length));
  const std::size_t bin = 20 + json_length;
  EXPECT_EQ(glb.substr(bin + 4, 4), std::string("BIN\0", 4));
  const std::string bytes = glb.substr(bin + 8, u32_at(glb, bin));
  EXPECT_EQ(bin + 8 + bytes.size(), glb.size());
  const std::string uri = gltf["buffers"][0]["uri"].get<std::string>();
  const std::string prefix = "data:application/octet-stream;base64,";
  ASSERT_EQ(uri.rfind(prefix, 0), 0u);
  EXPECT_EQ(base64_decoded(uri.substr(prefix.size())), bytes);
  json outer = gltf;
  outer["buffers"][0].erase("uri");
  EXPECT_EQ(inner, outer);
  EXPECT_EQ(gltf["skins"][0]["joints"].size(), gltf["nodes"].size() - 1);  // every node but the body's
  ASSERT_EQ(gltf["animations"].size(), 1u);
  EXPECT_EQ(gltf["animations"][0]["name"], "immeuble");
  EXPECT_EQ(gltf["animations"][0]["extras"]["key_postures"].size(), 2u);
}

// A file of several signs (which BVH refuses): one glTF animation per sign,
// each named like its sign, over the same skeleton.
TEST(ZebcCompile, EverySignOfAFileIsAnAnimationOfTheGltf) {
  fs::current_path(ZEBC_SOURCE_DIR);
  TempDir out;
  std::ofstream(out / "two.zbd") << "SEQUENCE \"un\"\n  KEY_POSTURE(0) {\n    HERE:\n      Place @PA(s) at @ST + <FWD | 3>\n  }\n"
                                    "End \"un\"\n\nSEQUENCE \"deux\"\n  KEY_POSTURE(0) {\n    HERE:\n      Place @PA(s) at @ST + <FWD | 4>\n"
                                    "  }\n  TRANSITION(5) { Accel 0 }\n  KEY_POSTURE(0) {\n    HERE:\n      Place @PA(s) at @ST + <FWD | 3>\n  }\n"
                                    "End \"deux\"\n";
  auto r = run_zebc({"compile", "--stdlib", "stdlib", out / "two.zbd", "--format", "gltf", "-o", out / "two.gltf"}, 300);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json gltf = json::parse(read_file(out / "two.gltf"));
  ASSERT_EQ(gltf["animations"].size(), 2u);
  EXPECT_EQ(gltf["animations"][0]["name"], "un");
  EXPECT_EQ(gltf["animations"][1]["name"], "deux");
  EXPECT_EQ(gltf["animations"][1]["extras"]["key_postures"].size(), 2u);
  auto bvh = run_zebc({"compile", "--stdlib", "stdlib", out / "two.zbd", "--format", "bvh", "-o", out / "two.bvh"}, 300);
  EXPECT_EQ(bvh.exit_code, 2);
}

