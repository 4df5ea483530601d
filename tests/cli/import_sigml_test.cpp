// `zebc import-sigml` and `.sigml` files given to the other commands, end to
// end: what is written (canonical, checks clean), the diagnostics of
// malformed, unknown and contradictory SiGML at their XML positions in every
// format, the summary, and the corpus of ZEBC_SHARED_DIR when it is there.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/json_schema.h"
#include "tests/support/process.h"
#include "tests/support/temp_dir.h"

namespace fs = std::filesystem;
using zebc::testing::read_file;
using zebc::testing::run_zebc;
using zebc::testing::TempDir;
using zebc::testing::validate_json;

namespace {

std::string data(const std::string& name) { return std::string(ZEBC_SOURCE_DIR) + "/tests/data/sigml/" + name; }

// A SiGML file in `dir` holding one sign whose manual part (with the
// attributes `manual_attributes`) is `body`; its path.
std::string one_sign(const TempDir& dir, const std::string& manual_attributes, const std::string& body) {
  const std::string path = dir / "sign.sigml";
  std::ofstream(path) << "<sigml><hamgestural_sign gloss=\"S\"><sign_manual" << manual_attributes << ">" << body
                      << "</sign_manual></hamgestural_sign></sigml>";
  return path;
}

const std::string kSymmetric = " both_hands=\"true\" lr_symm=\"true\"";

TEST(ImportSigml, WritesOneCanonicalSignPerFileThatChecksClean) {
  TempDir out;
  auto r = run_zebc({"import-sigml", data("one_hand.sigml"), data("two_hands.sigml"), "-o", out.path().string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"one_hand.zbd", "two_hands_1.zbd", "two_hands_2.zbd"})
    EXPECT_TRUE(fs::exists(out.path() / name)) << name;
  auto fmt = run_zebc({"fmt", "--check", out / "one_hand.zbd", out / "two_hands_1.zbd", out / "two_hands_2.zbd"});
  EXPECT_EQ(fmt.exit_code, 0) << fmt.out << fmt.err;
  auto check = run_zebc({"check", "--no-solve", out.path().string()});
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.err.find("0 errors, 0 warnings"), std::string::npos) << check.err;
}

TEST(ImportSigml, TranslatesHandshapeOrientationLocationAndMotion) {
  auto r = run_zebc({"import-sigml", data("one_hand.sigml")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"SEQUENCE \"TEST_POINT\"", "#HN_finger2(s)", "Orient DIR!palm(s) along FWD",
                           "Orient NRM!palm(s) along LEFT", "Place @PA(s) at @ST(r) + <FWD | [near_body]>",
                           "Arc @PA(s) : <UP |", "<FWD | [move_small]>", "mouth_picture picture=pOInt"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  EXPECT_NE(r.err.find("note[Z0808]"), std::string::npos) << r.err;
}

// HamNoSys gives the palm as if the fingers pointed out: with the fingers
// up, "palm down" faces away from the signer, and a mirrored weak hand's
// fingers point the other way.
TEST(ImportSigml, PalmOrientationIsRelativeToTheFingersAndMirrored) {
  TempDir dir;
  const std::string path = one_sign(dir, kSymmetric,
                                      "<handconfig handshape=\"flat\" extfidir=\"ul\" palmor=\"d\"/>"
                                      "<location_bodyarm location=\"chest\"/>");
  auto r = run_zebc({"import-sigml", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Orient DIR!palm(s) along UP + LEFT"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Orient DIR!palm(w) along UP + RIGHT"), std::string::npos) << r.out;
  // Fingers out, palm down, pitched up 45 degrees and turned 90 to the left.
  EXPECT_NE(r.out.find("Orient NRM!palm(s) along DOWN + LEFT"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Orient NRM!palm(w) along DOWN + RIGHT"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Place @PA(w) at @ST + <LEFT | [apart]>"), std::string::npos) << r.out;
}

// `second_*` is HamNoSys' "between two values", on the same hand: no weak
// hand appears in a one-handed sign.
TEST(ImportSigml, SecondValuesAreBetweenTwoOnTheSameHand) {
  TempDir dir;
  const std::string path = one_sign(dir, "",
                                      "<handconfig handshape=\"flat\" extfidir=\"u\" second_extfidir=\"o\" palmor=\"l\"/>"
                                      "<location_bodyarm location=\"chin\" second_location=\"chest\"/>"
                                      "<directedmotion direction=\"u\" second_direction=\"l\"/>");
  auto r = run_zebc({"import-sigml", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("(w)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Orient DIR!palm(s) along UP + FWD"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Place @PA(s) at @CHIN + 0.5 * (@ST - @CHIN)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("<UP + LEFT | [move]>"), std::string::npos) << r.out;
}

// A weak hand placed on the strong one moves with it: a symmetric motion
// does not move it a second time.
TEST(ImportSigml, AHandOnTheOtherIsCarriedNotMovedTwice) {
  TempDir dir;
  const std::string path = one_sign(dir, kSymmetric,
                                      "<handconfig handshape=\"flat\" extfidir=\"o\" palmor=\"l\"/>"
                                      "<handconstellation contact=\"touch\"><location_hand location=\"palm\"/>"
                                      "<location_hand location=\"palm\"/></handconstellation>"
                                      "<directedmotion direction=\"o\"/>");
  auto r = run_zebc({"import-sigml", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Place @PA(w) at @PA(s)\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Place @PA(w) at @PA(s) +"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("<FWD | [move]>"), std::string::npos) << r.out;
}

// specialfingers selects other fingers (finger2 with the little finger: the
// I of fingerspelling); fingerplay bends the extended fingers two by two.
TEST(ImportSigml, SpecialFingersAndFingerPlay) {
  TempDir dir;
  const std::string path = one_sign(dir, "",
                                      "<handconfig handshape=\"finger2\" specialfingers=\"5\" extfidir=\"u\" palmor=\"l\"/>"
                                      "<location_bodyarm location=\"chest\"/><fingerplay/>");
  auto r = run_zebc({"import-sigml", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* line : {"#HN_I_closed(s)", "#HN_L_straight(s)", "#HN_L_bent(s)", "// fingerplay"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
}

TEST(ImportSigml, TwoInputsWithOneStemGetTwoNames) {
  TempDir a, b, out;
  fs::copy_file(data("one_hand.sigml"), a / "x.sigml");
  fs::copy_file(data("one_hand.sigml"), b / "x.sigml");
  auto r = run_zebc({"import-sigml", a / "x.sigml", b / "x.sigml", "-o", out.path().string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out.path() / "x.zbd"));
  EXPECT_TRUE(fs::exists(out.path() / "x-2.zbd"));
}

TEST(ImportSigml, TruncatedXmlIsAnErrorAtWhereItStops) {
  TempDir out;
  auto r = run_zebc({"import-sigml", data("truncated.sigml"), "-o", out.path().string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("truncated.sigml:6:40: error[Z0801]"), std::string::npos) << r.err;
  EXPECT_EQ(out.entries(), 0u);
}

TEST(ImportSigml, UnknownValuesAttributesAndElementsArePlaced) {
  auto r = run_zebc({"import-sigml", data("unknown_values.sigml")});
  EXPECT_EQ(r.exit_code, 1);
  for (const char* at : {"unknown_values.sigml:5:19: error[Z0805]", "unknown_values.sigml:5:37: error[Z0805]",
                         "unknown_values.sigml:6:19: error[Z0805]", "unknown_values.sigml:6:30: error[Z0804]",
                         "unknown_values.sigml:7:25: error[Z0805]", "unknown_values.sigml:8:7: error[Z0803]",
                         "unknown_values.sigml:9:37: warning[Z0806]"})
    EXPECT_NE(r.err.find(at), std::string::npos) << at << "\n" << r.err;
}

TEST(ImportSigml, PalmAlongTheFingersIsAContradiction) {
  auto r = run_zebc({"import-sigml", data("contradiction.sigml")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("contradiction.sigml:5:7: error[Z0807]"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("NRM!palm"), std::string::npos) << r.out;
}

TEST(ImportSigml, AFileThatIsNotSigmlIsRefused) {
  auto r = run_zebc({"import-sigml", data("not_sigml.sigml")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not_sigml.sigml:2:1: error[Z0802]"), std::string::npos) << r.err;
}

TEST(ImportSigml, JsonDiagnosticsCarryTheXmlRange) {
  auto r = run_zebc({"import-sigml", "--format", "json", data("contradiction.sigml")});
  EXPECT_EQ(r.exit_code, 1);
  const auto d = nlohmann::json::parse(r.err.substr(0, r.err.find('\n')));
  EXPECT_EQ(d["code"], "Z0807");
  EXPECT_EQ(d["range"]["begin"]["line"], 5);
  EXPECT_EQ(d["range"]["begin"]["column"], 7);
}

TEST(ImportSigml, SummaryCountsFullPartlyAndLeftOut) {
  auto r = run_zebc({"import-sigml", "--summary", data("one_hand.sigml"), data("unknown_values.sigml")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("2 signs in 2 files"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("translated fully       1 (50.0 %)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("translated partly      1 (50.0 %)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("attribute `zigzag_style` of `directedmotion`"), std::string::npos) << r.out;
}

TEST(ImportSigml, CheckReadsSigmlDirectlyInEveryFormat) {
  auto text = run_zebc({"check", data("one_hand.sigml")});
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.err.find("1 sign, 2 key postures"), std::string::npos) << text.err;
  auto sarif = run_zebc({"check", "--no-solve", "--format", "sarif", data("contradiction.sigml")});
  EXPECT_EQ(sarif.exit_code, 1);
  EXPECT_NE(sarif.out.find("Z0807"), std::string::npos) << sarif.out;
  auto junit = run_zebc({"check", "--no-solve", "--format", "junit", data("one_hand.sigml")});
  EXPECT_EQ(junit.exit_code, 0) << junit.err;
  EXPECT_NE(junit.out.find("TEST_POINT"), std::string::npos) << junit.out;
}

// The non-manual tiers are not animated but carried: the JSON output of a
// `.sigml` names each feature with its tier and attributes, the sign's XML
// range, and what the translation left out; the output still validates.
TEST(ImportSigml, CompiledJsonCarriesTheNonManualFeaturesAndTheOrigin) {
  TempDir dir;
  const std::string path = dir / "nm.sigml";
  std::ofstream(path) << "<sigml>\n<hamgestural_sign gloss=\"NM\">\n<sign_nonmanual>\n"
                      << "<mouthing_tier><mouth_picture picture=\"nm\"/></mouthing_tier>\n"
                      << "<head_tier><head_movement movement=\"NO\" size=\"big\"/></head_tier>\n</sign_nonmanual>\n"
                      << "<sign_manual><handconfig handshape=\"flat\"/><handconfig extfidir=\"u\"/>"
                      << "<handconfig palmor=\"l\"/><location_bodyarm location=\"chest\"/>"
                      << "<directedmotion direction=\"o\" zigzag_style=\"wavy\"/></sign_manual>\n"
                      << "</hamgestural_sign>\n</sigml>\n";
  const std::string out = dir / "nm.json";
  auto r = run_zebc({"compile", path, "--format", "json", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string document = read_file(out);
  auto [status, messages] = validate_json(std::string(ZEBC_SOURCE_DIR) + "/docs/output.schema.json", document);
  EXPECT_EQ(status, 0) << messages;
  const nlohmann::json imported = nlohmann::json::parse(document)["signs"][0]["imported"];
  EXPECT_EQ(imported["gloss"], "NM");
  EXPECT_EQ(imported["range"].get<std::string>().rfind(path + ":2:1", 0), 0u) << imported.dump();
  ASSERT_EQ(imported["non_manual"].size(), 2u) << imported.dump();
  EXPECT_EQ(imported["non_manual"][0]["tier"], "mouthing_tier");
  EXPECT_EQ(imported["non_manual"][0]["attributes"]["picture"], "nm");
  EXPECT_EQ(imported["non_manual"][1]["feature"], "head_movement");
  EXPECT_EQ(imported["non_manual"][1]["attributes"]["movement"], "NO");
  EXPECT_EQ(imported["non_manual"][1]["animated"], false);
  ASSERT_EQ(imported["not_translated"].size(), 1u) << imported.dump();
  EXPECT_NE(imported["not_translated"][0].get<std::string>().find("zigzag_style"), std::string::npos);
}

// The diagnostics of the Zebedee stages (here, solving) are placed in the
// XML, at the element that made the statement (the location for the first
// key posture, the motion for the second, which moved the hand), with the
// translation's line as a note; none points into the unwritten
// `.sigml.zbd`, in text or SARIF.
TEST(ImportSigml, SolvingDiagnosticsPointIntoTheXml) {
  auto text = run_zebc({"check", data("unreachable.sigml")});
  std::istringstream lines(text.err);
  int located = 0;
  std::set<int> xml_lines;
  for (std::string line; std::getline(lines, line);) {
    const std::size_t colon = line.find(": warning[");
    if (colon == std::string::npos || line.rfind("<stdlib>", 0) == 0) continue;
    ++located;
    EXPECT_EQ(line.find(".sigml.zbd:"), std::string::npos) << line;
    const std::size_t at = line.find("unreachable.sigml:");
    ASSERT_NE(at, std::string::npos) << line;
    xml_lines.insert(std::stoi(line.substr(at + std::string("unreachable.sigml:").size())));
  }
  EXPECT_GT(located, 0) << text.err;
  for (int l : xml_lines) EXPECT_TRUE(l >= 5 && l <= 9) << l << "\n" << text.err;  // the manual part's elements
  EXPECT_TRUE(xml_lines.count(9)) << text.err;  // the directed motion's key posture
  EXPECT_NE(text.err.find("note: in the Zebedee translation"), std::string::npos) << text.err;
  auto sarif = run_zebc({"check", "--format", "sarif", data("unreachable.sigml")});
  const nlohmann::json log = nlohmann::json::parse(sarif.out);
  for (const nlohmann::json& r : log["runs"][0]["results"]) {
    const std::string uri = r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"];
    EXPECT_TRUE(uri.ends_with("unreachable.sigml") || uri.rfind("<stdlib>", 0) == 0) << uri;
  }
}

TEST(ImportSigml, CorpusImportsWithoutAnErrorOfItsOwnAndChecksClean) {
  const fs::path corpus = fs::path(ZEBC_SHARED_DIR) / "data/sigml-ngt/signs";
  if (!fs::is_directory(corpus)) GTEST_SKIP() << "no SiGML corpus " << corpus << " (set -DZEBC_SHARED_DIR=...)";
  TempDir out;
  auto r = run_zebc({"import-sigml", "--summary", corpus.string(), "-o", out.path().string()}, 600);
  EXPECT_LE(r.exit_code, 1) << r.err.substr(0, 2000);
  EXPECT_EQ(r.err.find("Z0005"), std::string::npos);
  const std::size_t at = r.out.find("translated fully");
  ASSERT_NE(at, std::string::npos) << r.out;
  const double full = std::stod(r.out.substr(r.out.find('(', at) + 1));
  EXPECT_GE(full, 90.0) << r.out;  // the goal
  auto check = run_zebc({"check", "--no-solve", out.path().string()}, 600);
  EXPECT_EQ(check.exit_code, 0) << check.err.substr(0, 2000);
}

}  // namespace
