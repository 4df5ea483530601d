// Lowering to the IR: what lands in the IR for valid inputs (the golden tests
// cover the diagnostics): expansion, hygiene, hands, folding, DEP binding.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <unistd.h>

#include "frontend/diagnostics/render.h"
#include "ir/sema/lower.h"

namespace fs = std::filesystem;
using namespace zebc;

namespace {

struct Lowered {
  std::optional<ir::Module> module;
  std::string diagnostics;  // text form
  std::size_t errors = 0;
  std::size_t warnings = 0;
};

Lowered lower_text(const std::string& text, sema::LowerOptions options = {}) {
  if (options.stdlib_dir.empty()) options.stdlib_dir = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  std::ostringstream out;
  diag::TextRenderer renderer(out);
  diags.add_consumer(&renderer);
  FileId file = sources.add_file(std::string(ZEBC_SOURCE_DIR) + "/tests/ir/inline.zbd", text);
  Lowered l;
  l.module = sema::lower_loaded(file, options, sources, diags);
  l.diagnostics = out.str();
  l.errors = diags.error_count();
  l.warnings = diags.warning_count();
  return l;
}

const char* kImmeuble = R"(
SEQUENCE "immeuble"
  DEP loc = @ABST + <FWD | medium>
  DEP height = large
  DEP foundation = medium

  KEY_POSTURE(0) {
    KEEP:
      For $h = s, w
        #L_closed($h)
        #R_closed($h)
        #M_closed($h)
        #wrench($h, small)
        Orient !palm($h) _|_ UP
      End
      Orient NRM!palm(w) along -NRM!palm(s)
    HERE:
      For $h = s, w
        Place @T_TIP($h) at [loc] - <DIR!index($h,3) | [foundation]>
      End
  }

  TRANSITION(10) {
    Accel 1
    For $h = s, w
      Arc @PA($h) : <0,0,0>
    End
  }

  KEY_POSTURE(5) {
    HERE:
      For $h = s, w
        Place @T_TIP($h) at [loc] - <DIR!index($h,3) | [foundation]> + <UP | [height]>
      End
  }
End "immeuble"
)";

const ir::SiteRef* place_subject(const ir::Sign& s, ir::ConstraintId id) {
  return std::get_if<ir::SiteRef>(&s.constraint(id).subject);
}

}  // namespace

TEST(SemaLower, ImmeubleLowersWithItsTimelineScopesAndDeps) {
  Lowered l = lower_text(kImmeuble);
  ASSERT_TRUE(l.module) << l.diagnostics;
  EXPECT_EQ(l.errors, 0u) << l.diagnostics;
  EXPECT_EQ(l.warnings, 0u) << l.diagnostics;
  ASSERT_EQ(l.module->signs.size(), 1u);
  const ir::Sign& s = l.module->signs[0];
  EXPECT_EQ(s.name, "immeuble");
  ASSERT_EQ(s.key_postures.size(), 2u);
  ASSERT_EQ(s.transitions.size(), 1u);
  EXPECT_EQ(s.key_postures[1].duration, 5);
  EXPECT_EQ(s.transitions[0].duration, 10);
  EXPECT_EQ(s.transitions[0].accel, 1);
  ASSERT_EQ(s.transitions[0].arcs.size(), 2u);
  EXPECT_EQ(s.transitions[0].arcs[0].site, (ir::SiteRef{"PA", ir::Side::Right, 0}));
  EXPECT_EQ(s.transitions[0].arcs[1].site, (ir::SiteRef{"PA", ir::Side::Left, 0}));

  const ir::KeyPosture& k0 = s.key_postures[0];
  // The last two of the first key posture are the HERE placements of the
  // thumb tips, strong (right) hand first; everything before is KEEP.
  ASSERT_GE(k0.constraints.size(), 4u);
  std::size_t n = k0.constraints.size();
  for (std::size_t i = 0; i + 2 < n; ++i) EXPECT_EQ(s.constraint(k0.constraints[i]).scope, ir::Scope::Keep) << i;
  const ir::Constraint& right = s.constraint(k0.constraints[n - 2]);
  EXPECT_EQ(right.scope, ir::Scope::Here);
  EXPECT_EQ(right.kind, ir::ConstraintKind::Place);
  EXPECT_EQ(*place_subject(s, k0.constraints[n - 2]), (ir::SiteRef{"T_TIP", ir::Side::Right, 0}));
  EXPECT_EQ(*place_subject(s, k0.constraints[n - 1]), (ir::SiteRef{"T_TIP", ir::Side::Left, 0}));
  EXPECT_EQ(s.expr(right.target).type, ir::Type::Point);
  // The For iteration is on the expansion stack.
  ASSERT_EQ(right.expansion.size(), 1u);
  EXPECT_EQ(right.expansion[0].macro, "");

  // The palms-facing constraint: NRM!palm(l) along the negated NRM!palm(r).
  bool found = false;
  for (ir::ConstraintId id : k0.constraints) {
    const ir::Constraint& c = s.constraint(id);
    auto* v = std::get_if<ir::BoneVectorRef>(&c.subject);
    if (v && *v == ir::BoneVectorRef{ir::VectorKind::Nrm, "palm", ir::Side::Left, 0} &&
        c.kind == ir::ConstraintKind::OrientAlong) {
      found = true;
      const ir::Expr& t = s.expr(c.target);
      EXPECT_EQ(t.type, ir::Type::Direction);
      auto* neg = std::get_if<ir::Arith>(&t.node);
      ASSERT_NE(neg, nullptr);
      EXPECT_EQ(neg->op, ir::Op::Neg);
      auto* read = std::get_if<ir::BoneVectorValue>(&s.expr(neg->lhs).node);
      ASSERT_NE(read, nullptr);
      EXPECT_EQ(read->vector, (ir::BoneVectorRef{ir::VectorKind::Nrm, "palm", ir::Side::Right, 0}));
    }
  }
  EXPECT_TRUE(found);
  // Constraints from macros carry the macro frame, innermost first.
  const ir::Constraint& first = s.constraint(k0.constraints[0]);
  ASSERT_GE(first.expansion.size(), 2u);
  EXPECT_EQ(first.expansion[0].macro, "L_closed");
  EXPECT_EQ(first.expansion.back().macro, "");

  // DEPs: bound to their defaults, folded, all used.
  ASSERT_EQ(s.deps.size(), 3u);
  EXPECT_EQ(s.deps[1].name, "height");
  EXPECT_EQ(s.deps[1].type, ir::Type::Length);
  auto* h = std::get_if<ir::ConstNumber>(&s.expr(s.deps[1].value).node);
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->value, 2.0);
  for (const auto& d : s.deps) EXPECT_TRUE(d.used) << d.name;
  EXPECT_EQ(s.deps[0].type, ir::Type::Point);
}

TEST(SemaLower, LeftHandednessSwapsTheStrongHand) {
  sema::LowerOptions o;
  o.handedness = ir::Handedness::Left;
  Lowered l = lower_text(kImmeuble, o);
  ASSERT_TRUE(l.module && l.module->signs.size() == 1) << l.diagnostics;
  const ir::Sign& s = l.module->signs[0];
  const auto& k0 = s.key_postures[0].constraints;
  EXPECT_EQ(place_subject(s, k0[k0.size() - 2])->side, ir::Side::Left);
  EXPECT_EQ(place_subject(s, k0.back())->side, ir::Side::Right);
  EXPECT_EQ(s.handedness, ir::Handedness::Left);
}

TEST(SemaLower, OverridesChangeOnlyTheBoundValue) {
  sema::LowerOptions o;
  o.dep_overrides = {{"height", "small"}, {"loc", "@ST + <FWD | large>"}};
  Lowered l = lower_text(kImmeuble, o);
  ASSERT_TRUE(l.module && l.module->signs.size() == 1) << l.diagnostics;
  Lowered base = lower_text(kImmeuble);
  const ir::Sign& s = l.module->signs[0];
  const ir::Sign& b = base.module->signs[0];
  EXPECT_TRUE(s.deps[1].overridden);
  EXPECT_EQ(s.deps[1].override_source, "--dep");
  EXPECT_EQ(std::get<ir::ConstNumber>(s.expr(s.deps[1].value).node).value, 0.5);
  EXPECT_FALSE(s.deps[2].overridden);
  EXPECT_EQ(s.constraints.size(), b.constraints.size());
  // The first KEEP constraints do not read any DEP: identical targets.
  EXPECT_EQ(s.exprs.size(), b.exprs.size() + 0) << "same shape of expressions";
}

TEST(SemaLower, ALaterOverrideWinsAndTheCommandLineBeatsTheFile) {
  fs::path json = fs::temp_directory_path() / "zebc_sema_deps_test.json";
  { std::ofstream(json) << R"({"height": "medium"})"; }
  sema::LowerOptions o;
  o.deps_json_path = json.string();
  Lowered from_file = lower_text(kImmeuble, o);
  ASSERT_TRUE(from_file.module && from_file.module->signs.size() == 1) << from_file.diagnostics;
  const ir::Sign& f = from_file.module->signs[0];
  EXPECT_EQ(std::get<ir::ConstNumber>(f.expr(f.deps[1].value).node).value, 1.0);
  EXPECT_EQ(f.deps[1].override_source, json.string());
  o.dep_overrides = {{"height", "small"}, {"height", "3"}};
  Lowered both = lower_text(kImmeuble, o);
  ASSERT_TRUE(both.module && both.module->signs.size() == 1) << both.diagnostics;
  const ir::Sign& s = both.module->signs[0];
  EXPECT_EQ(std::get<ir::ConstNumber>(s.expr(s.deps[1].value).node).value, 3.0);
  EXPECT_EQ(s.deps[1].type, ir::Type::Length);  // a number where a length is
  fs::remove(json);
}

TEST(SemaLower, AnInnerForVariableShadowsTheOuterOneForItsBodyOnly) {
  Lowered l = lower_text(R"(
SEQUENCE "t"
  KEY_POSTURE(0) {
    For $h = s
      For $h = w
        Place @PA($h) at @ST
      End
      Place @I_TIP($h) at @ST
    End
  }
End "t")");
  ASSERT_TRUE(l.module && l.module->signs.size() == 1) << l.diagnostics;
  const ir::Sign& s = l.module->signs[0];
  ASSERT_EQ(s.constraints.size(), 2u);
  EXPECT_EQ(std::get<ir::SiteRef>(s.constraints[ir::ConstraintId{0}].subject).side, ir::Side::Left);
  EXPECT_EQ(std::get<ir::SiteRef>(s.constraints[ir::ConstraintId{1}].subject).side, ir::Side::Right);
  EXPECT_EQ(s.constraints[ir::ConstraintId{0}].expansion.size(), 2u);
}

TEST(SemaLower, MacroParametersShadowTheCallersNamesAndArgumentsUseTheCallersScope) {
  Lowered l = lower_text(R"(
MACRO put($h, $d)
  spot := @ST + <$d | small>
  Place @PA($h) at spot
End
SEQUENCE "t"
  spot := @AB
  KEY_POSTURE(0) {
    For $h = w
      #put(s, $h)
    End
  }
End "t")");
  // `$d` is bound to the caller's `$h` (a hand): a type error inside the body,
  // reported once with the call as a note.
  EXPECT_EQ(l.errors, 1u) << l.diagnostics;
  EXPECT_NE(l.diagnostics.find("in expansion of macro `#put` called here"), std::string::npos) << l.diagnostics;
  Lowered ok = lower_text(R"(
MACRO put($h, $d)
  spot := @ST + <$d | small>
  Place @PA($h) at spot
End
SEQUENCE "t"
  spot := @AB
  KEY_POSTURE(0) {
    #put(s, UP)
    Place @PA(w) at spot
  }
End "t")");
  ASSERT_TRUE(ok.module && ok.module->signs.size() == 1) << ok.diagnostics;
  const ir::Sign& s = ok.module->signs[0];
  ASSERT_EQ(s.constraints.size(), 2u);
  // The macro's alias is its own; the sign's `spot` is untouched.
  const auto& inner = s.expr(s.constraints[ir::ConstraintId{0}].target);
  EXPECT_TRUE(std::holds_alternative<ir::Arith>(inner.node));
  const auto& outer = s.expr(s.constraints[ir::ConstraintId{1}].target);
  ASSERT_TRUE(std::holds_alternative<ir::SiteValue>(outer.node));
  EXPECT_EQ(std::get<ir::SiteValue>(outer.node).site.name, "AB");
}

TEST(SemaLower, ConstantsFoldAndDirectionsNormalise) {
  Lowered l = lower_text(R"(
SEQUENCE "t"
  KEY_POSTURE(0) {
    Orient DIR!palm(s) along <3, 0, 4>
    Place @PA(s) at @ST + 2 * <LEFT | medium> - <0, 1, 0> * 0.5
  }
End "t")");
  ASSERT_TRUE(l.module && l.module->signs.size() == 1) << l.diagnostics;
  const ir::Sign& s = l.module->signs[0];
  const auto& d = std::get<ir::ConstVector>(s.expr(s.constraints[ir::ConstraintId{0}].target).node).value;
  EXPECT_DOUBLE_EQ(d[0], 0.6);
  EXPECT_DOUBLE_EQ(d[2], 0.8);
  EXPECT_EQ(s.expr(s.constraints[ir::ConstraintId{0}].target).type, ir::Type::Direction);
  // @ST + (2,0,0) - (0,0.5,0): the site plus one folded vector... the parser
  // groups left to right, so ((@ST + v1) - v2) with both vectors constant.
  const auto& top = std::get<ir::Arith>(s.expr(s.constraints[ir::ConstraintId{1}].target).node);
  EXPECT_EQ(top.op, ir::Op::Sub);
  EXPECT_EQ(std::get<ir::ConstVector>(s.expr(top.rhs).node).value, (std::array<double, 3>{0, 0.5, 0}));
  const auto& left = std::get<ir::Arith>(s.expr(top.lhs).node);
  EXPECT_EQ(std::get<ir::ConstVector>(s.expr(left.rhs).node).value, (std::array<double, 3>{2, 0, 0}));
}

TEST(SemaLower, EveryExpressionIsReferencedOnce) {
  Lowered l = lower_text(kImmeuble);
  ASSERT_TRUE(l.module && l.module->signs.size() == 1) << l.diagnostics;
  const ir::Sign& s = l.module->signs[0];
  ir::PerExpr<int> refs(s.exprs.size(), 0);
  std::function<void(ir::ExprId)> walk = [&](ir::ExprId id) {
    ASSERT_TRUE(s.exprs.contains(id));
    ++refs[id];
    std::visit(
        [&](const auto& n) {
          using N = std::decay_t<decltype(n)>;
          if constexpr (std::is_same_v<N, ir::VectorOf>) { walk(n.x); walk(n.y); walk(n.z); }
          else if constexpr (std::is_same_v<N, ir::Scaled>) { walk(n.vector); walk(n.length); }
          else if constexpr (std::is_same_v<N, ir::Arith>) { walk(n.lhs); if (n.rhs.valid()) walk(n.rhs); }
        },
        s.expr(id).node);
  };
  for (const auto& c : s.constraints) walk(c.target);
  for (const auto& t : s.transitions)
    for (const auto& a : t.arcs) walk(a.bulge);
  for (const auto& d : s.deps) walk(d.value);
  for (ir::ExprId id : refs.ids()) EXPECT_EQ(refs[id], 1) << "expression " << id.index;
}

TEST(SemaLower, ASignWithErrorsIsLeftOutAndOthersKept) {
  Lowered l = lower_text(R"(
SEQUENCE "good"
  KEY_POSTURE(0) { Place @PA(s) at @ST }
End "good"
SEQUENCE "bad"
  KEY_POSTURE(0) { Place @PA(s) at @NOPE }
End "bad")");
  ASSERT_TRUE(l.module);
  EXPECT_EQ(l.errors, 1u);
  ASSERT_EQ(l.module->signs.size(), 1u);
  EXPECT_EQ(l.module->signs[0].name, "good");
}

TEST(SemaLower, AMissingFileIsAnIoFailure) {
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  sema::LowerOptions o;
  o.stdlib_dir = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
  EXPECT_FALSE(sema::lower_file("/no/such/file.zbd", o, sources, diags));
  ASSERT_EQ(diags.diagnostics().size(), 1u);
  EXPECT_EQ(diags.diagnostics()[0].code, diag::Code::FileNotFound);
}

// Every description shipped with zebc lowers without an error.
TEST(SemaLower, EveryStdlibAndExampleFileLowersCleanly) {
  std::size_t files = 0;
  for (const char* dir : {"stdlib", "examples"}) {
    fs::path root = fs::path(ZEBC_SOURCE_DIR) / dir;
    if (!fs::exists(root)) continue;
    for (const auto& e : fs::directory_iterator(root)) {
      if (e.path().extension() != ".zbd") continue;
      ++files;
      SourceManager sources;
      diag::DiagnosticEngine diags(sources);
      std::ostringstream out;
      diag::TextRenderer renderer(out);
      diags.add_consumer(&renderer);
      sema::LowerOptions o;
      o.stdlib_dir = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
      auto m = sema::lower_file(e.path().string(), o, sources, diags);
      EXPECT_TRUE(m) << e.path();
      EXPECT_EQ(diags.error_count(), 0u) << e.path() << "\n" << out.str();
    }
  }
  EXPECT_GE(files, 1u);
}

// The prelude and the vocabulary are read once per process while their text
// is the same: a stdlib edited between two lowerings (`zebc view --watch`)
// is read again, macro and skeleton alike.
TEST(SemaLower, AnEditedStdlibIsReadAgainInTheSameProcess) {
  const fs::path dir = fs::temp_directory_path() / ("zebc_stdlib_edit_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(std::string(ZEBC_SOURCE_DIR) + "/stdlib/skeleton.json", dir / "skeleton.json");
  auto write_macro = [&](const std::string& site) {
    std::ofstream(dir / "mine.zbd") << "MACRO put($h)\n  Place @PA($h) at @" << site << " + <FWD | 2>\nEnd\n";
  };
  sema::LowerOptions o;
  o.stdlib_dir = dir.string();
  const std::string sign = "SEQUENCE \"s\"\n  KEY_POSTURE(1) {\n    #put(s)\n  }\nEnd \"s\"\n";
  write_macro("ST");
  Lowered first = lower_text(sign, o);
  write_macro("NO");
  Lowered second = lower_text(sign, o);
  fs::remove_all(dir);
  ASSERT_TRUE(first.module && second.module) << first.diagnostics << second.diagnostics;
  auto target_site = [](const Lowered& l) {
    const ir::Sign& s = l.module->signs.at(0);
    for (const ir::Expr& e : s.exprs)
      if (const auto* site = std::get_if<ir::SiteValue>(&e.node)) return site->site.name;
    return std::string();
  };
  EXPECT_EQ(target_site(first), "ST");
  EXPECT_EQ(target_site(second), "NO");
}
