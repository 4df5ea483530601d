// The LSF lexicon (examples/lexicon/) end to end: `zebc check` lints it with
// no diagnostic for either handedness, it holds at least 60 signs, every
// file follows the lexicon's layout (one sign per file, named by the file's
// gloss, a header comment first), `zebc compile` solves every file, and the
// signs that solve with every constraint met keep doing so.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace fs = std::filesystem;
using nlohmann::json;
using zebc::testing::read_file;
using zebc::testing::run_zebc;

namespace {

constexpr std::size_t kMinimumSigns = 60;

const fs::path kLexicon = fs::path(ZEBC_SOURCE_DIR) / "examples" / "lexicon";

// The lexicon's sign files, sorted.
std::vector<fs::path> lexicon_files() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kLexicon))
    if (entry.path().extension() == ".zbd") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// `zebc check examples/lexicon --no-solve --format json --werror [extra]`,
// run from the repository root, as a parsed JSON document.
json check_lexicon(const std::vector<std::string>& extra = {}) {
  fs::current_path(ZEBC_SOURCE_DIR);
  std::vector<std::string> args{"check", "--stdlib", "stdlib", "examples/lexicon", "--no-solve", "--format", "json",
                                "--werror"};
  args.insert(args.end(), extra.begin(), extra.end());
  auto r = run_zebc(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.signal, 0);
  return json::parse(r.out);
}

void expect_clean(const json& report) {
  EXPECT_TRUE(report.at("diagnostics").empty()) << report.at("diagnostics").dump(2);
  const json& summary = report.at("summary");
  EXPECT_EQ(summary.at("errors").get<int>(), 0);
  EXPECT_EQ(summary.at("warnings").get<int>(), 0);
  EXPECT_GE(summary.at("signs").get<std::size_t>(), kMinimumSigns);
  // One sign per file: as many signs as files, and every file was checked.
  EXPECT_EQ(summary.at("signs").get<std::size_t>(), summary.at("files").get<std::size_t>());
  EXPECT_EQ(summary.at("files").get<std::size_t>(), lexicon_files().size());
}

TEST(Lexicon, ChecksWithNoDiagnosticRightHanded) { expect_clean(check_lexicon()); }

TEST(Lexicon, ChecksWithNoDiagnosticLeftHanded) { expect_clean(check_lexicon({"--left-handed"})); }

TEST(Lexicon, TextSummaryCountsTheSigns) {
  fs::current_path(ZEBC_SOURCE_DIR);
  auto r = run_zebc({"check", "--stdlib", "stdlib", "examples/lexicon", "--no-solve"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, std::regex(R"((\d+) signs?,)"))) << r.err;
  EXPECT_GE(std::stoul(m[1].str()), kMinimumSigns);
  EXPECT_NE(r.err.find("0 errors, 0 warnings"), std::string::npos) << r.err;
}

// Every file: a header comment naming the gloss, then exactly one
// SEQUENCE whose name (and End name) is the file's stem, lower-case ASCII.
TEST(Lexicon, OneSignPerFileNamedByItsGloss) {
  const auto files = lexicon_files();
  ASSERT_GE(files.size(), kMinimumSigns);
  const std::regex sequence(R"re(\bSEQUENCE\s+"([^"]*)")re", std::regex::icase);
  const std::regex end(R"re(\bEnd\s+"([^"]*)")re", std::regex::icase);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const std::string stem = file.stem().string();
    EXPECT_TRUE(std::regex_match(stem, std::regex("[a-z][a-z_]*"))) << "file names are lower-case ASCII glosses";
    const std::string text = read_file(file);
    EXPECT_EQ(text.rfind("// [", 0), 0u) << "a header comment `// [GLOSS] (...)` comes first";
    std::vector<std::string> names;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), sequence); it != std::sregex_iterator(); ++it)
      names.push_back((*it)[1].str());
    ASSERT_EQ(names.size(), 1u);
    EXPECT_EQ(names[0], stem);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(text, m, end));
    EXPECT_EQ(m[1].str(), stem);
  }
}

// Where the compile tests write the JSON they do not read.
std::string scratch_json() { return (fs::path(::testing::TempDir()) / "zebc_lexicon_test.json").string(); }

// Every file compiles (exit 0) and reports one line per key posture. A
// small search keeps this quick under the sanitizers: it checks that the
// solver accepts every description, not how well it meets them.
TEST(Lexicon, EveryFileCompiles) {
  fs::current_path(ZEBC_SOURCE_DIR);
  const std::regex key_posture(R"(\bKEY_POSTURE\s*\()", std::regex::icase);
  for (const fs::path& file : lexicon_files()) {
    SCOPED_TRACE(file.filename().string());
    const std::string text = read_file(file);
    const auto postures = static_cast<std::size_t>(
        std::distance(std::sregex_iterator(text.begin(), text.end(), key_posture), std::sregex_iterator()));
    // With -o, stdout carries the per-key-posture summary.
    auto r = run_zebc({"compile", "--stdlib", "stdlib", file.string(), "--explore", "8", "--refine", "1",
                       "--iterations", "10", "-j", "1", "-o", scratch_json()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.rfind(file.stem().string() + "\n", 0), 0u) << r.out;
    std::size_t reported = 0;
    for (std::size_t at = r.out.find("  key posture "); at != std::string::npos; at = r.out.find("  key posture ", at + 1))
      ++reported;
    EXPECT_EQ(reported, postures) << r.out;
  }
}

// Signs that the default solver settings (seed 1) solve with every
// constraint met, key posture by key posture: a regression guard. Today that
// is the whole lexicon but [RENCONTRER] (examples/lexicon/README.md,
// "Solving"): its second key posture, the two indexes side by side pointing
// straight up with the palms facing each other in front of the chest, was
// met only by a trunk bent 145 degrees before the arm took people's
// proportions, and is not met since.
TEST(Lexicon, FullySolvedSignsStaySolved) {
  fs::current_path(ZEBC_SOURCE_DIR);
  // The 71 signs met in full at seed 1 when this list was last measured
  // (2026-12-18, session 8; examples/lexicon/README.md, "Solving").
  const char* const kSolved[] = {
      "acheter", "aider", "aimer", "aller", "annee", "apprendre", "argent", "arreter", "au_revoir", "aujourdhui",
      "bebe", "bien", "boire", "bonjour", "cafe", "chaise", "chat", "comprendre", "content", "demain", "donner",
      "dormir", "ecrire", "enfant", "famille", "fatigue", "femme", "fenetre", "feu", "fini", "fleur", "grand", "heure",
      "hier", "homme", "il", "lait", "lire", "lune", "lunettes", "manger", "matin", "medecin", "non", "nous", "nuit",
      "oiseau", "ordinateur", "oui", "pain", "payer", "penser", "petit", "pleurer", "poisson", "porte", "prendre",
      "question", "regarder", "savoir", "signer", "soir", "soleil", "sourd", "telephone", "toi",
      "travail", "triste", "velo", "venir", "voir"};
  for (const char* sign : kSolved) {
    SCOPED_TRACE(sign);
    auto r = run_zebc({"compile", "--stdlib", "stdlib", "examples/lexicon/" + std::string(sign) + ".zbd", "-o",
                       scratch_json()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.find("unmet"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("key posture 2:"), std::string::npos) << r.out;
  }
}

}  // namespace
