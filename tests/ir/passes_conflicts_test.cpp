// Conflicting and repeated constraints (ir/passes/conflicts.h).
#include <gtest/gtest.h>

#include "ir/passes/conflicts.h"
#include "ir/passes/keep_propagation.h"
#include "tests/ir/ir_builder.h"

namespace zebc::testing {
namespace {
using diag::Code;
using ir::Scope;

TEST(Conflicts, OneSitePlacedAtTwoDifferentPointsIsAnError) {
  SourceManager sm;
  SignBuilder b(sm, "two");
  auto first = b.place(site("T_TIP", R), b.plus(b.read(site("ABST")), b.vec(0, 1, 0)));
  b.along(dir("palm", R), b.direction(0, 1, 0));
  auto second = b.place(site("T_TIP", R), b.plus(b.read(site("ABST")), b.vec(0, 2, 0)));
  auto ds = ir::find_conflicts(b.sign);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, Code::ConflictingPlacements);
  EXPECT_EQ(ds[0].severity, diag::Severity::Error);
  EXPECT_EQ(ds[0].message, "`@T_TIP(r)` is placed at two different points in key posture 1 of `two`");
  EXPECT_EQ(*ds[0].range, b[second].range);
  ASSERT_EQ(ds[0].notes.size(), 1u);
  EXPECT_EQ(ds[0].notes[0].message, "first placed here");
  EXPECT_EQ(*ds[0].notes[0].range, b[first].range);
}

TEST(Conflicts, StructurallyDifferentTargetsConflict) {
  SourceManager sm;
  SignBuilder b(sm);
  b.place(site("PA", L), b.read(site("ABST")));
  b.place(site("PA", L), b.read(site("ST")));
  b.place(site("PA", R), b.read(site("I_TIP", L)));
  b.place(site("PA", R), b.read(site("I_TIP", R)));
  auto ds = ir::find_conflicts(b.sign);
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds[0].code, Code::ConflictingPlacements);
  EXPECT_EQ(ds[1].code, Code::ConflictingPlacements);
}

TEST(Conflicts, TheSamePointTwiceIsAWarningWithConstantsComparedNumerically) {
  SourceManager sm;
  SignBuilder b(sm);
  b.place(site("T_TIP", R), b.plus(b.read(site("ABST")), b.vec(0, 0.5, 0)));
  // Another tree, the same value: <UP | 0.5> folds to <0, 0.5, 0>.
  auto again = b.place(site("T_TIP", R),
                       b.plus(b.read(site("ABST")), b.scaled(b.direction(0, 1, 0), b.number(0.5, ir::Type::Length))));
  auto ds = ir::find_conflicts(b.sign);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, Code::RepeatedConstraint);
  EXPECT_EQ(ds[0].severity, diag::Severity::Warning);
  EXPECT_EQ(*ds[0].range, b[again].range);
  EXPECT_NE(ds[0].message.find("placed twice at the same point"), std::string::npos);
}

TEST(Conflicts, OrientedAlongTwoDirectionsIsAnError) {
  SourceManager sm;
  SignBuilder b(sm);
  b.along(dir("palm", R), b.direction(0, 1, 0));
  b.along(dir("palm", R), b.direction(0, 0, 1));
  auto ds = ir::find_conflicts(b.sign);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, Code::ConflictingOrientations);
  EXPECT_NE(ds[0].message.find("along two different directions"), std::string::npos);
  EXPECT_EQ(ds[0].notes[0].message, "first oriented here");
}

TEST(Conflicts, DirectionsAreComparedAfterNormalisation) {
  SourceManager sm;
  SignBuilder b(sm);
  b.along(dir("palm", R), b.vec(0, 1, 0, ir::Type::Direction));
  b.along(dir("palm", R), b.vec(0, 3, 0, ir::Type::Direction));
  auto ds = ir::find_conflicts(b.sign);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, Code::RepeatedConstraint);
}

TEST(Conflicts, AlongAndPerpendicularConflictUnlessConstantAndAtRightAngles) {
  SourceManager sm;
  SignBuilder b(sm);
  b.along(dir("palm", R), b.direction(0, 0, 1));
  b.perp(dir("palm", R), b.direction(0, 1, 0));  // agrees: FWD is perpendicular to UP
  b.along(dir("palm", L), b.direction(0, 0, 1));
  b.perp(dir("palm", L), b.direction(0, 1, 1));  // cannot hold
  b.along(nrm("palm", L), b.neg(b.read(nrm("palm", R)), ir::Type::Direction));
  b.perp(nrm("palm", L), b.direction(0, 1, 0));  // undecided before solving: rejected
  auto ds = ir::find_conflicts(b.sign);
  ASSERT_EQ(ds.size(), 2u);
  for (const auto& d : ds) {
    EXPECT_EQ(d.code, Code::ConflictingOrientations);
    EXPECT_NE(d.message.find("both along a direction and perpendicular to another"), std::string::npos);
  }
  EXPECT_NE(ds[0].message.find("`DIR!palm(l)`"), std::string::npos);
  EXPECT_NE(ds[1].message.find("`NRM!palm(l)`"), std::string::npos);
}

TEST(Conflicts, SeveralPerpendicularsAreFineUnlessRepeated) {
  SourceManager sm;
  SignBuilder b(sm);
  b.perp(dir("palm", R), b.direction(0, 1, 0));
  b.perp(dir("palm", R), b.direction(1, 0, 0));
  b.perp(dir("palm", L), b.direction(0, 1, 0));
  b.perp(dir("palm", L), b.direction(0, -1, 0));  // the same plane
  auto ds = ir::find_conflicts(b.sign);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, Code::RepeatedConstraint);
  EXPECT_NE(ds[0].message.find("`DIR!palm(l)` is oriented twice the same way"), std::string::npos);
}

TEST(Conflicts, DifferentSubjectsOrKeyPosturesNeverConflict) {
  SourceManager sm;
  SignBuilder b(sm);
  b.place(site("PA", R), b.read(site("ABST")));
  b.place(site("PA", L), b.read(site("ST")));
  b.place(site("I_KN", R, 1), b.read(site("ST")));
  b.place(site("I_KN", R, 2), b.read(site("ABST")));
  b.along(dir("palm", R), b.direction(0, 1, 0));
  b.along(nrm("palm", R), b.direction(0, 0, 1));
  b.next_key_posture();
  b.place(site("PA", R), b.read(site("ST")));
  EXPECT_TRUE(ir::find_conflicts(b.sign).empty());
}

TEST(Conflicts, AKeepReplacedByTheNextKeyPostureIsNoConflict) {
  SourceManager sm;
  SignBuilder b(sm);
  b.place(site("PA", R), b.read(site("ABST")), Scope::Keep);
  b.along(dir("palm", R), b.direction(0, 1, 0), Scope::Keep);
  b.along(dir("palm", R), b.direction(0, 0, 1), Scope::Keep);  // a conflict, in key posture 1 only
  b.next_key_posture();
  b.place(site("PA", R), b.read(site("ST")));
  ir::propagate_keeps(b.sign);
  auto ds = ir::find_conflicts(b.sign);
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_NE(ds[0].message.find("key posture 1 of"), std::string::npos);
}

TEST(Conflicts, AConstraintFromAMacroPointsAtTheCall) {
  SourceManager sm;
  SignBuilder b(sm);
  b.along(dir("index", R, 1), b.direction(0, 1, 0));
  auto second = b.along(dir("index", R, 1), b.direction(0, 0, 1));
  b.sign.constraints[second].expansion.push_back({"I_closed", b.line_range(10)});
  b.sign.constraints[second].expansion.push_back({"", b.line_range(11)});
  auto ds = ir::find_conflicts(b.sign);
  ASSERT_EQ(ds.size(), 1u);
  ASSERT_EQ(ds[0].notes.size(), 3u);
  EXPECT_EQ(ds[0].notes[0].message, "in expansion of macro `#I_closed` called here");
  EXPECT_EQ(*ds[0].notes[0].range, b.line_range(10));
  EXPECT_EQ(ds[0].notes[1].message, "in an iteration of this `For` loop");
  EXPECT_EQ(ds[0].notes[2].message, "first oriented here");
}

}  // namespace
}  // namespace zebc::testing
