// The vocabulary reader and the "did you mean" helper.
#include <gtest/gtest.h>

#include "frontend/vocabulary/vocabulary.h"
#include "ir/sema/suggest.h"

using namespace zebc;

TEST(SemaVocabulary, ReadsTheShippedSkeleton) {
  const std::optional<vocabulary::Vocabulary> v =
      vocabulary::Vocabulary::load(std::string(ZEBC_SOURCE_DIR) + "/stdlib/skeleton.json");
  const auto* pa = v->site("PA");
  ASSERT_NE(pa, nullptr);
  EXPECT_NE(pa->form_with(1), nullptr);
  EXPECT_EQ(pa->form_with(0), nullptr);
  const auto* ab = v->site("AB");
  ASSERT_NE(ab, nullptr);
  EXPECT_NE(ab->form_with(0), nullptr);
  EXPECT_NE(ab->form_with(1), nullptr);
  const auto* index = v->bone("index");
  ASSERT_NE(index, nullptr);
  const auto* f = index->form_with(2);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->phalanx_min, 1);
  EXPECT_EQ(f->phalanx_max, 3);
  for (const char* bone : {"palm", "forearm", "arm", "clavicle", "head", "neck", "thorax", "thumb", "index", "middle",
                           "ring", "little"})
    EXPECT_NE(v->bone(bone), nullptr) << bone;
  EXPECT_EQ(v->site("pa"), nullptr) << "names are case-sensitive";
}

TEST(SemaVocabulary, RejectsMalformedVocabularies) {
  // The reason a text is refused, from the one exception of data files.
  auto refusal = [](const std::string& text) -> std::string {
    try {
      vocabulary::Vocabulary::parse(text);
    } catch (const DataError& e) {
      return e.what();
    }
    return "(read without an error)";
  };
  EXPECT_EQ(refusal("{"), "not valid JSON");
  EXPECT_NE(refusal(R"({"vocabulary": {"sites": {}}})").find("bones"), std::string::npos);
  EXPECT_NE(refusal(R"({"vocabulary": {"sites": {"X": {"forms": [{"args": "three"}]}}, "bones": {}}})").find("three"),
            std::string::npos);
  EXPECT_THROW(
      vocabulary::Vocabulary::parse(R"({"vocabulary": {"sites": {}, "bones": {"b": {"forms": [{"args": "hand_phalanx"}]}}}})"),
      DataError);
  const vocabulary::Vocabulary ok =
      vocabulary::Vocabulary::parse(R"({"vocabulary": {"sites": {"X": {"forms": [{"args": "none"}]}}, "bones": {}}})");
  EXPECT_EQ(ok.site_names(), std::vector<std::string>{"X"});
  EXPECT_EQ(vocabulary::usage("@I_KN", {vocabulary::Arguments::HandPhalanx, 1, 3}), "@I_KN(h, 1..3)");
}

TEST(SemaSuggest, ClosestIsAPlausibleTypoOnly) {
  EXPECT_EQ(sema::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(sema::edit_distance("", "abc"), 3u);
  EXPECT_EQ(sema::edit_distance("lco", "loc"), 1u) << "a transposition is one edit";
  std::vector<std::string> sites{"T_TIP", "I_TIP", "PA", "ST"};
  EXPECT_EQ(sema::closest("T_TPI", sites), "T_TIP");
  EXPECT_EQ(sema::closest("pa", sites), "PA");
  EXPECT_EQ(sema::closest("completely_different", sites), std::nullopt);
  EXPECT_EQ(sema::closest("PA", sites), std::nullopt) << "an exact name is not a suggestion";
}
