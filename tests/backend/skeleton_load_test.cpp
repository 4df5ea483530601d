// The standard skeleton loads, and carries the whole vocabulary of
// docs/language.md section 6 (sites) and 5 (bones) with the right argument forms.
#include <gtest/gtest.h>

#include <set>

#include "backend/skeleton/model.h"
#include "tests/backend/skeleton_fixture.h"

namespace {

using zebc::skeleton::find_bone_vector;
using zebc::skeleton::find_site;
using zebc::skeleton::language_key;
using zebc::skeleton::Side;
using zebc::testing::stdlib_skeleton;

const Side kSides[] = {Side::Left, Side::Right};

TEST(SkeletonLoad, StandardSkeletonHasTheThesisStructure) {
  const auto& m = stdlib_skeleton();
  EXPECT_EQ(m.unit_cm, 7.0);
  EXPECT_EQ(m.bone_count(), 47);  // 5 spine + 2 x (clavicle, shoulder, elbow, wrist, 12 finger, 5 thumb)
  EXPECT_EQ(m.dof_count(), 75);
  EXPECT_EQ(m.thumbs.size(), 2u);
  // Parents come before children in the flat arrays.
  for (zebc::skeleton::BoneId b : m.bones()) {
    if (m.bone_parent[b].valid()) {
      EXPECT_LT(m.bone_parent[b].index, b.index);
    }
  }
  EXPECT_FALSE(m.bone_parent[zebc::skeleton::BoneId{0}].valid());
}

TEST(SkeletonLoad, EveryUnsidedAndSidedTorsoAndHeadSiteExists) {
  const auto& m = stdlib_skeleton();
  for (const char* name : {"AB", "ABST", "ST", "NK", "HEAD", "CH", "BEB", "FH", "NO", "MO", "CHIN"}) {
    EXPECT_TRUE(find_site(m, name)) << name;
  }
  for (const char* name : {"AB", "ABST", "ST", "NK", "ARMpit", "HEAD", "CH", "CB", "FH", "EB", "EBi", "EBe", "EYE",
                           "CK", "EAR", "NO", "SH", "ARM", "ARMsh", "EL", "ELi", "F_ARM", "F_ARMi", "PA", "H_BACK",
                           "H_EDGE", "WR", "WRi", "WRt", "viande"}) {
    for (Side s : kSides) EXPECT_TRUE(find_site(m, language_key(name, s))) << name;
  }
  for (const char* name : {"BEB", "MO", "CHIN", "PA", "SH"}) {
    // Only the forms of section 6: BEB is unsided, PA is sided only.
    const bool sided = std::string(name) == "PA" || std::string(name) == "SH";
    EXPECT_EQ(find_site(m, name).has_value(), !sided) << name;
  }
}

TEST(SkeletonLoad, EveryFingerSiteExistsForEachHandAndPhalanx) {
  const auto& m = stdlib_skeleton();
  for (const char* x : {"T", "I", "M", "R", "L"}) {
    for (Side s : kSides) {
      for (const char* what : {"_TIP", "_PAD", "_NA"}) EXPECT_TRUE(find_site(m, language_key(std::string(x) + what, s)));
      for (const char* what : {"_BACK", "_INT", "_KN", "_KNi", "_KNl", "_t"}) {
        for (int n = 1; n <= 3; ++n) EXPECT_TRUE(find_site(m, language_key(std::string(x) + what, s, n)));
        EXPECT_FALSE(find_site(m, language_key(std::string(x) + what, s, 4)));
        EXPECT_FALSE(find_site(m, language_key(std::string(x) + what, s)));
      }
    }
  }
  // Sited on the bone of its phalanx.
  EXPECT_EQ(m.bone_name[m.site(*find_site(m, "I_KN(l,2)")).bone], "index_2_l");
  EXPECT_EQ(m.bone_name[m.site(*find_site(m, "T_BACK(r,1)")).bone], "thumb_1_r");
  EXPECT_EQ(m.bone_name[m.site(*find_site(m, "PA(r)")).bone], "wrist_r");
}

TEST(SkeletonLoad, LanguageBonesMapToSkeletonBones) {
  const auto& m = stdlib_skeleton();
  for (const char* b : {"head", "neck", "thorax"}) EXPECT_TRUE(find_bone_vector(m, b)) << b;
  for (const char* b : {"palm", "forearm", "arm", "clavicle"}) {
    for (Side s : kSides) EXPECT_TRUE(find_bone_vector(m, language_key(b, s))) << b;
  }
  for (const char* f : {"thumb", "index", "middle", "ring", "little"}) {
    for (Side s : kSides) {
      for (int n = 1; n <= 3; ++n) EXPECT_TRUE(find_bone_vector(m, language_key(f, s, n))) << f;
    }
  }
  EXPECT_EQ(m.bone_name[find_bone_vector(m, "index(l,3)")->bone], "index_3_l");
  EXPECT_EQ(m.bone_name[find_bone_vector(m, "palm(r)")->bone], "wrist_r");
}

TEST(SkeletonLoad, TheVocabularyIsTheOnlyOriginOfSiteNames) {
  const auto& m = stdlib_skeleton();
  std::set<std::string> names;
  for (const auto& s : m.sites) EXPECT_TRUE(names.insert(s.name).second) << s.name;
  EXPECT_EQ(names.size(), m.sites.size());
}

}  // namespace
