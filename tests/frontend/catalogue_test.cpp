// The diagnostics catalogue: codes unique and well formed, each one used by
// some stage (a code nobody emits is dead weight, or a missing diagnostic).
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "frontend/diagnostics/catalogue.h"
#include "frontend/diagnostics/messages.h"

using namespace zebc::diag;
namespace fs = std::filesystem;

TEST(Catalogue, CodesAreUniqueAndWellFormed) {
  std::set<std::string_view> ids, names;
  auto well_formed = [](std::string_view id) {
    return id.size() == 5 && id[0] == 'Z' && id[1] == '0' && id[2] >= '0' && id[2] <= '8' &&
           std::isdigit(static_cast<unsigned char>(id[3])) && std::isdigit(static_cast<unsigned char>(id[4]));
  };
  for (const auto& c : catalogue()) {
    EXPECT_TRUE(ids.insert(c.id).second) << "duplicated code " << c.id;
    EXPECT_TRUE(names.insert(c.name).second) << "duplicated name " << c.name;
    EXPECT_TRUE(well_formed(c.id)) << c.id;
    EXPECT_FALSE(c.summary.empty()) << c.id;
    EXPECT_FALSE(c.explanation.empty()) << c.id;
    // Carbon style: lowercase start, no final period.
    EXPECT_FALSE(std::isupper(static_cast<unsigned char>(c.summary.front()))) << c.id << ": " << c.summary;
    EXPECT_NE(c.summary.back(), '.') << c.id;
    EXPECT_EQ(&info(c.code), &c);
    EXPECT_EQ(find_code(c.id), &c);
  }
}

TEST(Catalogue, CodesAreInAscendingOrderWithinTheFile) {
  std::string_view previous;
  for (const auto& c : catalogue()) {
    EXPECT_LT(previous, c.id) << "codes must be declared in order";
    previous = c.id;
  }
}

TEST(Catalogue, FindAndClosest) {
  EXPECT_NE(find_code("z0101"), nullptr);
  EXPECT_EQ(find_code("Z9999"), nullptr);
  EXPECT_EQ(closest_code("Z0110x").id, "Z0110");
}

namespace {

// The C++ sources outside the catalogue, the docs and the tests.
const std::string& source_tree() {
  static const std::string all = [] {
    std::string text;
    for (const char* dir : {"frontend", "ir", "backend", "tools"}) {
      fs::path root = fs::path(ZEBC_SOURCE_DIR) / dir;
      if (!fs::exists(root)) continue;
      for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (!e.is_regular_file() || e.path().filename() == "catalogue.def") continue;
        auto ext = e.path().extension();
        if (ext != ".cpp" && ext != ".h") continue;
        std::ifstream in(e.path());
        std::stringstream ss;
        ss << in.rdbuf();
        text += ss.str();
      }
    }
    return text;
  }();
  return all;
}

// Whether `ref` occurs as a whole name (not the prefix of a longer one).
bool used(const std::string& ref) {
  const std::string& all = source_tree();
  for (std::size_t at = all.find(ref); at != std::string::npos; at = all.find(ref, at + 1)) {
    char next = at + ref.size() < all.size() ? all[at + ref.size()] : ' ';
    if (!std::isalnum(static_cast<unsigned char>(next)) && next != '_') return true;
  }
  return false;
}

}  // namespace

// Every code is emitted somewhere: through one of its messages, or named as
// `Code::Name` (the tests of the renderers make diagnostics directly).
TEST(Catalogue, EveryCodeIsUsedInTheSourceTree) {
  ASSERT_FALSE(source_tree().empty());
  for (const auto& c : catalogue()) {
    bool found = used("Code::" + std::string(c.name));
    for (const auto& w : words())
      if (w.code == c.code && !w.note) found = found || used("msg::" + std::string(w.name));
    EXPECT_TRUE(found) << c.id << " (" << c.name << ") is never used outside the catalogue";
  }
}

TEST(Catalogue, EveryMessageAndNoteIsUsed) {
  for (const auto& w : words())
    EXPECT_TRUE(used("msg::" + std::string(w.name))) << w.name << " is never used outside the catalogue";
}

// A diagnostic's message is made only from the catalogue's words: no stage
// calls `Diagnostic::make` with words of its own (messages.h does, for them).
TEST(Catalogue, NoStageWritesItsOwnMessages) {
  for (const char* dir : {"frontend", "ir", "backend", "tools"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(ZEBC_SOURCE_DIR) / dir)) {
      auto ext = e.path().extension();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".h") || e.path().filename() == "messages.h") continue;
      std::ifstream in(e.path());
      std::stringstream ss;
      ss << in.rdbuf();
      EXPECT_EQ(ss.str().find("Diagnostic::make("), std::string::npos)
          << e.path().string() << " makes a diagnostic outside the catalogue's messages";
    }
  }
}

TEST(Catalogue, WordsAreUniqueAndBesideTheirCode) {
  std::set<std::string_view> names;
  std::size_t previous = 0;
  for (const auto& w : words()) {
    EXPECT_TRUE(names.insert(w.name).second) << "duplicated message name " << w.name;
    EXPECT_FALSE(w.format.empty()) << w.name;
    const auto code = static_cast<std::size_t>(w.code);
    EXPECT_LE(previous, code) << w.name << " is not written beside its code " << info(w.code).id;
    previous = code;
  }
}

// Carbon's style: a message starts in lower case (or with a name in
// backticks, or an argument) and has no final period.
TEST(Catalogue, MessagesFollowTheHouseStyle) {
  for (const auto& w : words()) {
    if (w.note) continue;
    EXPECT_FALSE(std::isupper(static_cast<unsigned char>(w.format.front()))) << w.name << ": " << w.format;
    EXPECT_NE(w.format.back(), '.') << w.name << ": " << w.format;
  }
}

TEST(Catalogue, AMessageMakesItsDiagnostic) {
  const zebc::SourceRange at{zebc::FileId{0}, 3, 7};
  Diagnostic d = msg::ExpectedFound(at, "`End`", "`Place`");
  EXPECT_EQ(d.code, Code::UnexpectedToken);
  EXPECT_EQ(d.severity, info(Code::UnexpectedToken).default_severity);
  EXPECT_EQ(d.message, "expected `End`, found `Place`");
  ASSERT_TRUE(d.range.has_value());
  EXPECT_EQ(d.range->begin, 3u);
  EXPECT_EQ(msg::DurationNegative(std::nullopt, -0.5).message, "duration -0.5 is negative");
  EXPECT_FALSE(msg::DurationNegative(std::nullopt, -0.5).range.has_value());
  EXPECT_EQ(msg::LabelsGoInKeyPosture(), "`KEEP:` and `HERE:` go directly inside `KEY_POSTURE(...) { ... }`");
  EXPECT_EQ(msg::JointDegrees(12.345), "12.3\u00b0");
}

TEST(Catalogue, EveryCodeIsDocumented) {
  std::ifstream in(std::string(ZEBC_SOURCE_DIR) + "/docs/diagnostics.md");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  ASSERT_FALSE(doc.empty());
  for (const auto& c : catalogue())
    EXPECT_NE(doc.find("### " + std::string(c.id) + " `" + std::string(c.name) + "`"), std::string::npos)
        << c.id << " is not documented in docs/diagnostics.md";
}
