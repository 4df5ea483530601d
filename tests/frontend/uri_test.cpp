// Paths in URIs (frontend/source/uri.h): what the SARIF log and the language
// server write, and what the server reads back from an editor.
#include <gtest/gtest.h>

#include "frontend/source/uri.h"

namespace zebc {
namespace {

TEST(Uri, APathKeepsItsUnreservedCharactersAndSlashes) {
  EXPECT_EQ(percent_encoded_path("/home/a-b/c_d.e~f/sign.zbd"), "/home/a-b/c_d.e~f/sign.zbd");
  EXPECT_EQ(percent_encoded_path("dossier/ça va.zbd"), "dossier/%C3%A7a%20va.zbd");
  EXPECT_EQ(percent_encoded_path("a%b#c?d"), "a%25b%23c%3Fd");
}

TEST(Uri, DecodingUndoesEncodingAndKeepsAStrayPercent) {
  const std::string path = "/tmp/éà ü/%/x.zbd";
  EXPECT_EQ(percent_decoded(percent_encoded_path(path)), path);
  EXPECT_EQ(percent_decoded("%C3%a7a"), "ça");
  EXPECT_EQ(percent_decoded("100%"), "100%");
  EXPECT_EQ(percent_decoded("%G1%4"), "%G1%4");
}

}  // namespace
}  // namespace zebc
