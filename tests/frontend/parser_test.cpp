// Every grammar rule, checked through the AST it builds (kinds, fields and
// source ranges), plus the structural checks the AST builder makes.
#include <gtest/gtest.h>

#include "tests/frontend/parse_helpers.h"

using namespace zebc;
using namespace zebc::ast;
using zebc::testing::Parsed;
using zebc::testing::parse_text;

namespace {

// A sign whose first key posture holds `body`.
std::string in_key_posture(const std::string& body) {
  return "SEQUENCE \"t\"\n  KEY_POSTURE(0) {\n" + body + "\n  }\nEnd \"t\"\n";
}

const Sequence& only_sequence(const Parsed& p) {
  EXPECT_EQ(p.file.items.size(), 1u);
  return std::get<Sequence>(p.file.items.at(0));
}

const KeyPosture& first_key_posture(const Parsed& p) {
  return std::get<KeyPosture>(only_sequence(p).timeline.at(0));
}

// The statements of the first section of the first key posture.
const std::vector<StmtId>& first_stmts(const Parsed& p) { return first_key_posture(p).sections.at(0).stmts; }

// Parses `expr` as the point of a Place statement and returns it.
struct ExprCase {
  Parsed p;
  ExprId id;
};
ExprCase expr_of(const std::string& expr) {
  ExprCase c{parse_text(in_key_posture("Place @X at " + expr)), {}};
  EXPECT_TRUE(c.p.diagnostics().empty()) << expr;
  if (!c.p.diagnostics().empty()) return c;
  c.id = std::get<PlaceStmt>(c.p.stmt(first_stmts(c.p).at(0)).node).point;
  return c;
}

void expect_clean(const Parsed& p) {
  for (const auto& d : p.diagnostics()) ADD_FAILURE() << "unexpected diagnostic: " << d.message;
}

}  // namespace

// ---------------------------------------------------------------- files and items

TEST(Parser, EmptyFileAndCommentsOnly) {
  auto p = parse_text("// nothing\n/* at\n all */\n");
  expect_clean(p);
  EXPECT_TRUE(p.file.items.empty());
}

TEST(Parser, UseItem) {
  auto p = parse_text("USE \"lib/hands.zbd\"\nuse \"a\\\"b\"\n");
  expect_clean(p);
  ASSERT_EQ(p.file.items.size(), 2u);
  const auto& u = std::get<Use>(p.file.items[0]);
  EXPECT_EQ(u.path, "lib/hands.zbd");
  EXPECT_EQ(p.text(u.path_range), "\"lib/hands.zbd\"");
  EXPECT_EQ(p.text(u.range), "USE \"lib/hands.zbd\"");
  EXPECT_EQ(std::get<Use>(p.file.items[1]).path, "a\"b");
}

TEST(Parser, SequenceWithNameAndEndName) {
  auto p = parse_text("SEQUENCE \"immeuble\"\n KEY_POSTURE(0) { }\nEnd \"immeuble\"\n");
  expect_clean(p);
  const auto& s = only_sequence(p);
  EXPECT_EQ(s.name, "immeuble");
  EXPECT_EQ(p.text(s.name_range), "\"immeuble\"");
  ASSERT_TRUE(s.end_name.has_value());
  EXPECT_EQ(*s.end_name, "immeuble");
  EXPECT_EQ(p.text(s.end_name_range), "\"immeuble\"");
  EXPECT_EQ(p.text(s.range), "SEQUENCE \"immeuble\"\n KEY_POSTURE(0) { }\nEnd \"immeuble\"");
}

TEST(Parser, SequenceWithoutEndNameAndWithMismatchParses) {
  // The End name is checked by semantic analysis, not the parser.
  auto p = parse_text("SEQUENCE \"a\" KEY_POSTURE(0) {} End\nSEQUENCE \"b\" KEY_POSTURE(0) {} End \"c\"");
  expect_clean(p);
  ASSERT_EQ(p.file.items.size(), 2u);
  EXPECT_FALSE(std::get<Sequence>(p.file.items[0]).end_name.has_value());
  EXPECT_EQ(*std::get<Sequence>(p.file.items[1]).end_name, "c");
}

TEST(Parser, MacroWithParamsAndBody) {
  auto p = parse_text("MACRO wrench($h, $size)\n  Place @T_TIP($h) at @I_TIP($h) + <FWD | $size>\n  #I_open($h)\nEnd\n"
                      "MACRO nothing() End");
  expect_clean(p);
  ASSERT_EQ(p.file.items.size(), 2u);
  const auto& m = std::get<Macro>(p.file.items[0]);
  EXPECT_EQ(m.name, "wrench");
  EXPECT_EQ(p.text(m.name_range), "wrench");
  ASSERT_EQ(m.params.size(), 2u);
  EXPECT_EQ(m.params[0].name, "h");
  EXPECT_EQ(m.params[1].name, "size");
  EXPECT_EQ(p.text(m.params[1].range), "$size");
  ASSERT_EQ(m.body.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<PlaceStmt>(p.stmt(m.body[0]).node));
  EXPECT_TRUE(std::holds_alternative<CallStmt>(p.stmt(m.body[1]).node));
  const auto& empty = std::get<Macro>(p.file.items[1]);
  EXPECT_TRUE(empty.params.empty());
  EXPECT_TRUE(empty.body.empty());
}

TEST(Parser, MacroBodyMayHoldAnyStatement) {
  auto p = parse_text("MACRO m($h) Accel 1 Arc @PA($h) : <0,0,1> Orient !palm($h) _|_ UP End");
  expect_clean(p);
  EXPECT_EQ(std::get<Macro>(p.file.items[0]).body.size(), 3u);
}

TEST(Parser, DepAndAliasDeclarations) {
  auto p = parse_text("SEQUENCE \"s\"\n DEP loc = @ABST + <FWD | medium>\n DEP height = large\n up2 := UP * 2\n"
                      " KEY_POSTURE(0) {}\nEnd\n");
  expect_clean(p);
  const auto& s = only_sequence(p);
  ASSERT_EQ(s.decls.size(), 3u);
  const auto& loc = std::get<Dep>(s.decls[0].node);
  EXPECT_EQ(loc.name, "loc");
  EXPECT_EQ(p.text(loc.name_range), "loc");
  EXPECT_EQ(p.text(loc.value), "@ABST + <FWD | medium>");
  EXPECT_EQ(p.text(loc.range), "DEP loc = @ABST + <FWD | medium>");
  const auto& alias = std::get<AliasStmt>(p.stmt(std::get<StmtId>(s.decls[2].node)).node);
  EXPECT_EQ(alias.name, "up2");
  EXPECT_EQ(p.text(alias.value), "UP * 2");
}

TEST(Parser, DeclarationAfterTimelineIsReported) {
  auto p = parse_text("SEQUENCE \"s\" KEY_POSTURE(0) {} DEP x = 1 End");
  EXPECT_TRUE(p.has_code(diag::Code::DeclarationAfterTimeline));
}

// ---------------------------------------------------------------- timeline

TEST(Parser, TimelineKeepsSourceOrderAndDurations) {
  auto p = parse_text("SEQUENCE \"s\" KEY_POSTURE(0) {} TRANSITION(10) { Accel 1 } KEY_POSTURE(5) {} End");
  expect_clean(p);
  const auto& tl = only_sequence(p).timeline;
  ASSERT_EQ(tl.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<KeyPosture>(tl[0]));
  const auto& t = std::get<Transition>(tl[1]);
  EXPECT_EQ(p.text(t.duration), "10");
  EXPECT_EQ(std::get<NumberExpr>(p.expr(t.duration).node).value, 10);
  EXPECT_EQ(p.text(t.range), "TRANSITION(10) { Accel 1 }");
  EXPECT_EQ(p.text(std::get<KeyPosture>(tl[2]).duration), "5");
}

TEST(Parser, TimelineThatDoesNotAlternateStillParses) {
  // Alternation and negative durations are semantic errors.
  auto p = parse_text("SEQUENCE \"s\" KEY_POSTURE(-1) {} KEY_POSTURE(0) {} TRANSITION(1) {} End");
  expect_clean(p);
  EXPECT_EQ(only_sequence(p).timeline.size(), 3u);
}

TEST(Parser, SectionsKeepHereAndUnlabelled) {
  auto p = parse_text(in_key_posture("#a(s)\nKEEP:\n #b(s)\n #c(s)\nHERE:\n #d(s)\nkeep:"));
  expect_clean(p);
  const auto& sections = first_key_posture(p).sections;
  ASSERT_EQ(sections.size(), 4u);
  EXPECT_EQ(sections[0].label, SectionLabel::None);
  EXPECT_FALSE(sections[0].label_range.valid());
  EXPECT_EQ(sections[0].stmts.size(), 1u);
  EXPECT_EQ(sections[1].label, SectionLabel::Keep);
  EXPECT_EQ(p.text(sections[1].label_range), "KEEP:");
  EXPECT_EQ(p.text(sections[1].range), "KEEP:\n #b(s)\n #c(s)");
  EXPECT_EQ(sections[1].stmts.size(), 2u);
  EXPECT_EQ(sections[2].label, SectionLabel::Here);
  EXPECT_EQ(sections[2].stmts.size(), 1u);
  EXPECT_EQ(sections[3].label, SectionLabel::Keep);  // an empty trailing section
  EXPECT_TRUE(sections[3].stmts.empty());
}

TEST(Parser, SectionLabelOutsideKeyPostureIsReported) {
  for (const char* text : {"SEQUENCE \"s\" KEY_POSTURE(0) {} TRANSITION(1) { KEEP: Accel 0 } KEY_POSTURE(0) {} End",
                           "MACRO m() HERE: End", "SEQUENCE \"s\" KEEP: KEY_POSTURE(0) {} End",
                           "SEQUENCE \"s\" KEY_POSTURE(0) { For $h = s, w KEEP: End } End"}) {
    auto p = parse_text(text);
    EXPECT_TRUE(p.has_code(diag::Code::LabelOutsideKeyPosture)) << text;
  }
}

// ---------------------------------------------------------------- statements

TEST(Parser, PlaceStatement) {
  auto p = parse_text(in_key_posture("Place @T_TIP($h) at [loc] - <DIR!index($h,3) | [foundation]>"));
  expect_clean(p);
  const auto& s = p.stmt(first_stmts(p).at(0));
  const auto& place = std::get<PlaceStmt>(s.node);
  EXPECT_EQ(p.text(s.range), "Place @T_TIP($h) at [loc] - <DIR!index($h,3) | [foundation]>");
  EXPECT_EQ(p.text(place.site), "@T_TIP($h)");
  EXPECT_EQ(p.text(place.point), "[loc] - <DIR!index($h,3) | [foundation]>");
}

TEST(Parser, OrientAlongAndPerpendicular) {
  auto p = parse_text(in_key_posture("Orient NRM!palm(w) along -NRM!palm(s)\nOrient !palm($h) _|_ UP"));
  expect_clean(p);
  const auto& along = std::get<OrientAlongStmt>(p.stmt(first_stmts(p).at(0)).node);
  EXPECT_EQ(p.text(along.vector), "NRM!palm(w)");
  EXPECT_EQ(p.text(along.direction), "-NRM!palm(s)");
  EXPECT_TRUE(std::holds_alternative<NegExpr>(p.expr(along.direction).node));
  const auto& perp = std::get<OrientPerpStmt>(p.stmt(first_stmts(p).at(1)).node);
  EXPECT_EQ(p.text(perp.vector), "!palm($h)");
  EXPECT_EQ(p.text(perp.direction), "UP");
}

TEST(Parser, MacroCall) {
  auto p = parse_text(in_key_posture("#wrench($h, small)\n#HS_flat(s)\n#none()"));
  expect_clean(p);
  const auto& c = std::get<CallStmt>(p.stmt(first_stmts(p).at(0)).node);
  EXPECT_EQ(c.macro, "wrench");
  EXPECT_EQ(p.text(c.name_range), "#wrench");
  ASSERT_EQ(c.args.size(), 2u);
  EXPECT_EQ(std::get<VarRefExpr>(p.expr(c.args[0]).node).name, "h");
  EXPECT_EQ(std::get<IdentExpr>(p.expr(c.args[1]).node).name, "small");
  EXPECT_TRUE(std::get<CallStmt>(p.stmt(first_stmts(p).at(2)).node).args.empty());
}

TEST(Parser, NestedForLoops) {
  auto p = parse_text(in_key_posture("For $h = s, w\n  For $f = 1, 2, 3\n    #X($h, $f)\n  End\n  #Y($h)\nEnd"));
  expect_clean(p);
  const auto& outer_stmt = p.stmt(first_stmts(p).at(0));
  const auto& outer = std::get<ForStmt>(outer_stmt.node);
  EXPECT_EQ(outer.var, "h");
  EXPECT_EQ(p.text(outer.var_range), "$h");
  ASSERT_EQ(outer.values.size(), 2u);
  ASSERT_EQ(outer.body.size(), 2u);
  const auto& inner = std::get<ForStmt>(p.stmt(outer.body[0]).node);
  EXPECT_EQ(inner.values.size(), 3u);
  EXPECT_EQ(inner.body.size(), 1u);
  EXPECT_EQ(p.text(outer_stmt.range).substr(0, 13), "For $h = s, w");
  EXPECT_EQ(p.text(outer_stmt.range).back(), 'd');  // ends with its End
}

TEST(Parser, AliasStatement) {
  auto p = parse_text(in_key_posture("top := @ST + <UP | small>\nPlace @PA(s) at top"));
  expect_clean(p);
  const auto& a = std::get<AliasStmt>(p.stmt(first_stmts(p).at(0)).node);
  EXPECT_EQ(a.name, "top");
  EXPECT_EQ(p.text(a.value), "@ST + <UP | small>");
}

TEST(Parser, TransitionStatementsAccelAndArc) {
  auto p = parse_text(
      "SEQUENCE \"s\" KEY_POSTURE(0) {}\n TRANSITION(10) {\n  Accel -0.5\n  For $h = s, w\n   Arc @PA($h) : <0,1,0>\n  End\n"
      "  #m(s)\n }\n KEY_POSTURE(1) {} End");
  expect_clean(p);
  const auto& t = std::get<Transition>(only_sequence(p).timeline.at(1));
  ASSERT_EQ(t.stmts.size(), 3u);
  const auto& accel = std::get<AccelStmt>(p.stmt(t.stmts[0]).node);
  EXPECT_EQ(p.text(accel.value), "-0.5");
  const auto& f = std::get<ForStmt>(p.stmt(t.stmts[1]).node);
  const auto& arc = std::get<ArcStmt>(p.stmt(f.body.at(0)).node);
  EXPECT_EQ(p.text(arc.site), "@PA($h)");
  EXPECT_EQ(p.text(arc.bulge), "<0,1,0>");
}

TEST(Parser, StatementsInTheWrongBlockAreReported) {
  auto a = parse_text("SEQUENCE \"s\" KEY_POSTURE(0) { Accel 1 } End");
  EXPECT_TRUE(a.has_code(diag::Code::StatementNotAllowedHere));
  auto b = parse_text("SEQUENCE \"s\" KEY_POSTURE(0) {} TRANSITION(1) { Place @PA(s) at @ST } KEY_POSTURE(0) {} End");
  EXPECT_TRUE(b.has_code(diag::Code::StatementNotAllowedHere));
  auto c = parse_text("SEQUENCE \"s\" KEY_POSTURE(0) {} TRANSITION(1) { For $h = s Arc @PA($h) : <0,0,0> End } End");
  expect_clean(c);
}

// ---------------------------------------------------------------- expressions

TEST(Parser, NumberAndIdent) {
  auto n = expr_of("1.53");
  EXPECT_DOUBLE_EQ(std::get<NumberExpr>(n.p.expr(n.id).node).value, 1.53);
  auto i = expr_of("medium");
  EXPECT_EQ(std::get<IdentExpr>(i.p.expr(i.id).node).name, "medium");
}

TEST(Parser, SitesWithAndWithoutArguments) {
  auto a = expr_of("@ABST");
  const auto& s = std::get<SiteExpr>(a.p.expr(a.id).node);
  EXPECT_EQ(s.name, "ABST");
  EXPECT_FALSE(s.has_args);
  auto b = expr_of("@I_KN($h, 2)");
  const auto& t = std::get<SiteExpr>(b.p.expr(b.id).node);
  EXPECT_EQ(t.name, "I_KN");
  EXPECT_EQ(b.p.text(t.name_range), "@I_KN");
  EXPECT_TRUE(t.has_args);
  ASSERT_EQ(t.args.size(), 2u);
  EXPECT_EQ(b.p.text(t.args[1]), "2");
  auto c = expr_of("@PA()");
  EXPECT_TRUE(std::get<SiteExpr>(c.p.expr(c.id).node).has_args);
}

TEST(Parser, BoneVectorsOfEveryKind) {
  auto d = expr_of("DIR!index($h,3)");
  const auto& dv = std::get<BoneVectorExpr>(d.p.expr(d.id).node);
  EXPECT_EQ(dv.kind, BoneVectorKind::Dir);
  EXPECT_EQ(dv.bone, "index");
  EXPECT_EQ(d.p.text(dv.bone_range), "index");
  EXPECT_EQ(dv.args.size(), 2u);
  auto n = expr_of("nrm!palm(w)");  // keywords are case-insensitive
  EXPECT_EQ(std::get<BoneVectorExpr>(n.p.expr(n.id).node).kind, BoneVectorKind::Nrm);
  auto p = expr_of("!head");
  const auto& pv = std::get<BoneVectorExpr>(p.p.expr(p.id).node);
  EXPECT_EQ(pv.kind, BoneVectorKind::Plain);
  EXPECT_FALSE(pv.has_args);
}

TEST(Parser, VectorsAndScaledVectors) {
  auto v = expr_of("<1, -2, 0.5>");
  const auto& vec = std::get<VectorExpr>(v.p.expr(v.id).node);
  EXPECT_EQ(v.p.text(vec.x), "1");
  EXPECT_EQ(v.p.text(vec.y), "-2");
  EXPECT_EQ(v.p.text(vec.z), "0.5");
  auto s = expr_of("<<1,0,0> | [len] * 2>");
  const auto& sv = std::get<ScaledVectorExpr>(s.p.expr(s.id).node);
  EXPECT_TRUE(std::holds_alternative<VectorExpr>(s.p.expr(sv.vector).node));
  EXPECT_EQ(s.p.text(sv.length), "[len] * 2");
}

TEST(Parser, VectorWithoutThreeComponentsIsReported) {
  for (const char* v : {"<1, 2>", "<1>", "<1, 2, 3, 4>"}) {
    auto p = parse_text(in_key_posture(std::string("Place @X at ") + v));
    EXPECT_TRUE(p.has_code(diag::Code::VectorArity)) << v;
  }
}

TEST(Parser, DepRefAndVarRef) {
  auto d = expr_of("[ loc ]");
  EXPECT_EQ(std::get<DepRefExpr>(d.p.expr(d.id).node).name, "loc");
  auto v = expr_of("$h");
  EXPECT_EQ(std::get<VarRefExpr>(v.p.expr(v.id).node).name, "h");
}

TEST(Parser, PrecedenceAndAssociativity) {
  auto a = expr_of("@A + UP * 2 - <1,0,0>");
  // ((@A + (UP * 2)) - <1,0,0>)
  const auto& sub = std::get<BinaryExpr>(a.p.expr(a.id).node);
  EXPECT_EQ(sub.op, BinaryOp::Sub);
  EXPECT_EQ(a.p.text(sub.lhs), "@A + UP * 2");
  const auto& add = std::get<BinaryExpr>(a.p.expr(sub.lhs).node);
  EXPECT_EQ(add.op, BinaryOp::Add);
  EXPECT_EQ(std::get<BinaryExpr>(a.p.expr(add.rhs).node).op, BinaryOp::Mul);
  // Unary minus binds tighter than `*`.
  auto n = expr_of("-2 * UP");
  const auto& mul = std::get<BinaryExpr>(n.p.expr(n.id).node);
  EXPECT_EQ(mul.op, BinaryOp::Mul);
  EXPECT_TRUE(std::holds_alternative<NegExpr>(n.p.expr(mul.lhs).node));
}

TEST(Parser, Parentheses) {
  auto p = expr_of("(@A - @B) * 2");
  const auto& mul = std::get<BinaryExpr>(p.p.expr(p.id).node);
  const auto& paren = std::get<ParenExpr>(p.p.expr(mul.lhs).node);
  EXPECT_EQ(p.p.text(mul.lhs), "(@A - @B)");
  EXPECT_EQ(p.p.text(paren.inner), "@A - @B");
}

TEST(Parser, TypeErrorsAreLeftToSemanticAnalysis) {
  auto p = parse_text(in_key_posture("Place UP at @PA(s)\nOrient @PA(s) along 3\n#m(<1,2,3> * <1,2,3>)"));
  expect_clean(p);
}

TEST(Parser, KeywordsAreCaseInsensitive) {
  auto p = parse_text("sequence \"s\" key_posture(0) { keep: place @A at @B ORIENT !palm(s) ALONG UP "
                      "for $h = s end } transition(1) { ACCEL 0 arc @A : <0,0,0> } Key_Posture(0) {} END");
  expect_clean(p);
  EXPECT_EQ(only_sequence(p).timeline.size(), 3u);
}

TEST(Parser, CommentsAnywhere) {
  auto p = parse_text("SEQUENCE /* name */ \"s\" // sign\n KEY_POSTURE(0) { Place @A /* here */ at @B // x\n } End");
  expect_clean(p);
}

// ---------------------------------------------------------------- errors and robustness

TEST(Parser, SeveralErrorsInOneRun) {
  auto p = parse_text(in_key_posture("Place @A @B\nOrient !palm(s) along\nPlace @C at <1,2>\nx = 3"));
  std::size_t errors = p.diags->error_count();
  EXPECT_GE(errors, 3u);
}

TEST(Parser, ErrorCapStopsWithOneNote) {
  std::string text;
  for (int i = 0; i < 200; ++i) text += "? ";
  auto p = parse_text(text);
  EXPECT_EQ(p.diags->error_count(), 50u);
  EXPECT_TRUE(p.has_code(diag::Code::TooManyErrors));
  EXPECT_EQ(p.diagnostics().back().code, diag::Code::TooManyErrors);
}

// The parse stops at the error limit with most tokens not yet read: they
// are freed with the token list that owns their memory.
TEST(Parser, ErrorCapInTheParserStopsBeforeTheLastToken) {
  std::string body;
  for (int i = 0; i < 200; ++i) body += "Place at @ST\n";
  auto p = parse_text(in_key_posture(body) + in_key_posture("Place @A at @B"));
  EXPECT_EQ(p.diags->error_count(), 50u);
  EXPECT_TRUE(p.has_code(diag::Code::TooManyErrors));
}

TEST(Parser, DeepParenthesesGiveADiagnosticNotAStackOverflow) {
  std::string text = in_key_posture("Place @A at " + std::string(100000, '(') + "1" + std::string(100000, ')'));
  auto p = parse_text(text);
  EXPECT_TRUE(p.has_code(diag::Code::NestingTooDeep));
  EXPECT_EQ(p.diags->error_count(), 1u);
}

TEST(Parser, DeepVectorBracketsAndMinusRuns) {
  auto a = parse_text(in_key_posture("Place @A at " + std::string(100000, '<')));
  EXPECT_TRUE(a.has_code(diag::Code::NestingTooDeep));
  auto b = parse_text(in_key_posture("Place @A at " + std::string(100000, '-') + "1"));
  EXPECT_TRUE(b.has_code(diag::Code::NestingTooDeep));
  std::string fors;
  for (int i = 0; i < 1000; ++i) fors += "For $h = s ";
  auto c = parse_text(in_key_posture(fors));
  EXPECT_TRUE(c.has_code(diag::Code::NestingTooDeep));
}

TEST(Parser, NestingJustUnderTheLimitParses) {
  // 256 levels in total, counting SEQUENCE and the key posture's brace.
  std::string text = in_key_posture("Place @A at " + std::string(250, '(') + "1" + std::string(250, ')'));
  auto p = parse_text(text);
  expect_clean(p);
}

// `first`, then `count` times `op` and `term`.
std::string chain(const std::string& first, const std::string& op, const std::string& term, int count) {
  std::string out = first;
  for (int i = 0; i < count; ++i) out += " " + op + " " + term;
  return out;
}

// The one diagnostic of a file refused for a chain too deep, before parsing.
void expect_refused_chain(const Parsed& p, std::size_t operators, std::string_view starts_with) {
  ASSERT_EQ(p.diagnostics().size(), 1u);
  const diag::Diagnostic& d = p.diagnostics()[0];
  EXPECT_EQ(d.code, diag::Code::NestingTooDeep);
  EXPECT_EQ(d.message, "an expression chains " + std::to_string(operators) +
                           " operators, nesting deeper than 256 levels; the file is not parsed");
  ASSERT_TRUE(d.range.has_value());
  EXPECT_EQ(p.sources->contents(p.id).substr(d.range->begin, starts_with.size()), starts_with);
  EXPECT_TRUE(p.file.items.empty());
}

TEST(Parser, LongOperatorChainsAreRefusedBeforeParsing) {
  expect_refused_chain(parse_text(in_key_posture("Place @A at " + chain("7", "+", "1", 100000))), 100000, "7 + 1");
  // 256 sums nest 257 levels; 255 nest 256, the limit.
  expect_refused_chain(parse_text(in_key_posture("Place @A at " + chain("7", "-", "1", 256))), 256, "7 - 1");
  expect_clean(parse_text(in_key_posture("Place @A at " + chain("1", "+", "1", 255))));
  expect_refused_chain(parse_text(in_key_posture("Place @A at " + chain("2", "*", "UP", 256))), 256, "2 * UP");
  expect_clean(parse_text(in_key_posture("Place @A at " + chain("2", "*", "UP", 255))));
}

TEST(Parser, OperatorChainsAreCountedAtTheirOwnLevel) {
  // Sites' and bone vectors' arguments continue their operand; a prefix
  // minus starts the chain.
  expect_refused_chain(parse_text(in_key_posture("Place @A at -@PA(s) " + chain("", "+", "!palm(s)", 300))), 300,
                       "-@PA(s)");
  expect_refused_chain(parse_text(in_key_posture("Place @A at <1, " + chain("x", "+", "1", 300) + ", 0>")), 300,
                       "x + 1");
  // Products of separate terms do not add up, nor do bracketed chains.
  expect_clean(parse_text(in_key_posture("Place @A at " + chain("1", "+", "2 * UP", 200))));
  const std::string inner = "(" + chain("1", "+", "1", 200) + ")";
  expect_clean(parse_text(in_key_posture("Place @A at " + chain(inner, "+", inner, 2))));
}

TEST(Parser, ChainsThatAreNotOneExpressionAreNotAddedUp) {
  // Two chains side by side: a syntax error, not a chain of 400.
  auto p = parse_text(in_key_posture("Place @A at " + chain("1", "+", "1", 200) + " " + chain("1", "+", "1", 200)));
  EXPECT_FALSE(p.has_code(diag::Code::NestingTooDeep));
  EXPECT_TRUE(p.has_code(diag::Code::UnexpectedToken));
  // Across statements, each chain counts alone.
  const std::string two = "x := " + chain("1", "+", "1", 200) + "\ny := " + chain("1", "+", "1", 200);
  EXPECT_FALSE(parse_text(in_key_posture(two)).has_code(diag::Code::NestingTooDeep));
}

TEST(Parser, DeepOperandsInALongChainAreCappedInTheAst) {
  // 200 sums over a vector nested 60 deep: 261 levels, which only the AST
  // measures; the file is parsed and the expression alone refused.
  std::string vector = "1";
  for (int i = 0; i < 60; ++i) vector = "<" + vector + ", 0, 0>";
  auto p = parse_text(in_key_posture("Place @A at " + chain(vector, "+", "1", 200)));
  ASSERT_EQ(p.diagnostics().size(), 1u);
  EXPECT_EQ(p.diagnostics()[0].message, "expression nests deeper than 256 levels (a chain of 260 operators)");
  EXPECT_EQ(p.file.items.size(), 1u);
}

TEST(Parser, FileRangeCoversTheWholeFile) {
  auto p = parse_text("SEQUENCE \"s\" KEY_POSTURE(0) {} End\n\n");
  EXPECT_EQ(p.file.range.begin, 0u);
  EXPECT_EQ(p.file.range.end, p.sources->contents(p.id).size());
}
