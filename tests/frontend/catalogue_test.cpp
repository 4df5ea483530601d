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

// Every code must be referenced as `Code::Name` somewhere in the source tree
// outside the catalogue itself, the docs and the tests.
TEST(Catalogue, EveryCodeIsUsedInTheSourceTree) {
  std::string all;
  for (const char* dir : {"frontend", "ir", "backend", "tools"}) {
    fs::path root = fs::path(ZEBC_SOURCE_DIR) / dir;
    if (!fs::exists(root)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (!e.is_regular_file()) continue;
      auto ext = e.path().extension();
      if (ext != ".cpp" && ext != ".h") continue;
      std::ifstream in(e.path());
      std::stringstream ss;
      ss << in.rdbuf();
      all += ss.str();
    }
  }
  ASSERT_FALSE(all.empty());
  for (const auto& c : catalogue()) {
    std::string ref = "Code::" + std::string(c.name);
    std::size_t at = all.find(ref);
    bool found = false;
    while (at != std::string::npos) {
      char next = at + ref.size() < all.size() ? all[at + ref.size()] : ' ';
      if (!std::isalnum(static_cast<unsigned char>(next)) && next != '_') {
        found = true;
        break;
      }
      at = all.find(ref, at + 1);
    }
    EXPECT_TRUE(found) << c.id << " (" << c.name << ") is never used outside the catalogue";
  }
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
