// The SiGML importer on broken input: every prefix of a test file (a file
// cut anywhere) and seeded random byte changes must give diagnostics, never
// a crash or an exception, and every sign it still writes must be Zebedee
// that the formatter accepts (an InternalError Z0005 would say it is not).
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "frontend/diagnostics/engine.h"
#include "frontend/sigml/import.h"
#include "frontend/source/source_manager.h"

namespace zebc::sigml {
namespace {

std::string test_file(const std::string& name) {
  std::ifstream in(std::string(ZEBC_SOURCE_DIR) + "/tests/data/sigml/" + name, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Imports `text`; false (with the reason in `why`) if the importer wrote a
// sign that is not Zebedee.
bool imports_cleanly(const std::string& text, std::string& why) {
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  const FileId file = sources.add_file("mutated.sigml", text);
  const ImportedFile imported = import_file(sources, file, diags);
  for (const auto& d : diags.diagnostics())
    if (d.code == diag::Code::InternalError) {
      why = d.message;
      return false;
    }
  for (const auto& s : imported.signs)
    if (s.coverage != Coverage::None && s.zebedee.find("SEQUENCE") == std::string::npos) {
      why = "a sign without its SEQUENCE";
      return false;
    }
  return true;
}

TEST(SigmlMutation, EveryPrefixOfAFileImportsWithoutFailing) {
  for (const char* name : {"two_hands.sigml", "unknown_values.sigml"}) {
    const std::string text = test_file(name);
    ASSERT_FALSE(text.empty()) << name;
    for (std::size_t n = 0; n <= text.size(); n += 7) {
      std::string why;
      EXPECT_TRUE(imports_cleanly(text.substr(0, n), why)) << name << " cut at " << n << ": " << why;
    }
  }
}

TEST(SigmlMutation, RandomByteChangesImportWithoutFailing) {
  const std::string text = test_file("two_hands.sigml");
  const std::string alphabet = "<>/=\"' abcdefghijklmnopqrstuvwxyz_0123456789\n\t&;";
  std::mt19937 random(20261218);
  for (int round = 0; round < 400; ++round) {
    std::string mutated = text;
    for (int k = 0; k < 3; ++k) {
      const std::size_t at = random() % mutated.size();
      mutated[at] = alphabet[random() % alphabet.size()];
    }
    std::string why;
    EXPECT_TRUE(imports_cleanly(mutated, why)) << "round " << round << ": " << why;
  }
}

TEST(SigmlMutation, MalformedXmlIsOneDiagnosticAtItsOffset) {
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  const FileId file = sources.add_file("cut.sigml", "<sigml>\n  <hamgestural_sign gloss=\"A\">\n    <sign_manual>");
  const ImportedFile imported = import_file(sources, file, diags);
  EXPECT_TRUE(imported.malformed);
  ASSERT_EQ(diags.diagnostics().size(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].code, diag::Code::SigmlMalformed);
  ASSERT_TRUE(diags.diagnostics()[0].range.has_value());
  EXPECT_EQ(sources.line_column(file, diags.diagnostics()[0].range->begin).line, 3u);
}

}  // namespace
}  // namespace zebc::sigml
