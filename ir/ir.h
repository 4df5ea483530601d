// The typed intermediate representation: what semantic analysis produces and
// the backend consumes. Fully expanded (no macro, loop, alias or variable is
// left), every name resolved, every expression typed, hands bound to sides.
//
// Layout (Carbon's habit): each Sign owns flat arrays of expressions and
// constraints addressed by typed ids; nothing is a pointer, so an IR can be
// copied, dumped and compared cheaply.
//
//   Module
//    └ Sign { name, deps, timeline = KeyPosture (Transition KeyPosture)* }
//        KeyPosture { duration, constraints (in dependency order) }
//        Transition { duration, accel, arcs }
//        Constraint { kind, scope, subject, target, range, expansion stack }
//
// Subjects and the values a target reads are named in the language's terms
// (site `PA` of side r, bone `index` phalanx 3 of side l, DIR or NRM); the
// backend maps them to its skeleton through stdlib/skeleton.json, the one
// source of these names.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "frontend/sigml/non_manual.h"
#include "frontend/source/index.h"
#include "frontend/source/indexed_vector.h"
#include "frontend/source/source_range.h"
#include "ir/kinds.h"

namespace zebc::ir {

// ------------------------------------------------------------------ types

// docs/language.md section 5.
enum class Type : std::uint8_t { Number, Length, Hand, Direction, Vector, Point, BoneVector, Site };
const char* type_name(Type t);  // "number", "length", ... (as diagnostics print them)


// ------------------------------------------------------------------ references

// A body site as the language names it, resolved: `@PA(s)` for a right-handed
// signer is {name "PA", side Right}; `@I_KN($h,2)` is {"I_KN", side, 2}.
struct SiteRef {
  std::string name;
  Side side = Side::None;
  std::uint8_t phalanx = 0;  // 0: the site takes no phalanx
  friend bool operator==(const SiteRef&, const SiteRef&) = default;
};

enum class VectorKind : std::uint8_t { Dir, Nrm };  // `!bone` is Dir

// A bone vector, resolved: `DIR!index(l,3)` is {Dir, "index", Left, 3}.
struct BoneVectorRef {
  VectorKind kind = VectorKind::Dir;
  std::string bone;
  Side side = Side::None;
  std::uint8_t phalanx = 0;  // 0: the bone takes no phalanx
  friend bool operator==(const BoneVectorRef&, const BoneVectorRef&) = default;
};

// ------------------------------------------------------------------ expressions

using ExprId = Index<struct ExprTag>;              // into Sign::exprs
using ConstraintId = Index<struct ConstraintTag>;  // into Sign::constraints

// A sign's tables, and what a pass keeps beside them: exprs[id], posture_of[constraint].
template <class T>
using PerExpr = IndexedVector<ExprTag, T>;
template <class T>
using PerConstraint = IndexedVector<ConstraintTag, T>;

// A constant: a number, a length in skeleton units (size words already
// converted: small 0.5, medium 1, large 2), a unit direction, a vector.
struct ConstNumber { double value = 0; };
struct ConstVector { std::array<double, 3> value{}; };  // Direction or Vector by the node's type
struct SiteValue { SiteRef site; };                    // reads where a site is (a Point)
struct BoneVectorValue { BoneVectorRef vector; };      // reads a bone vector (a BoneVector)
struct VectorOf { ExprId x, y, z; };                   // `<x, y, z>` with non-constant parts
struct Scaled { ExprId vector, length; };              // `<V | L>`
enum class Op : std::uint8_t { Add, Sub, Mul, Neg };
struct Arith { Op op = Op::Add; ExprId lhs, rhs; };    // rhs unused for Neg
// A target already computed by another constraint of the same key posture
// (static substitution, docs/language.md section 7): reads that constraint's target.
struct TargetOf { ConstraintId constraint; };

using ExprNode = std::variant<ConstNumber, ConstVector, SiteValue, BoneVectorValue, VectorOf,
                              Scaled, Arith, TargetOf>;

struct Expr {
  Type type = Type::Number;
  ExprNode node;
  SourceRange range;  // the source text it came from
};

// ------------------------------------------------------------------ constraints

// Here: this key posture only. Keep: declared KEEP here. Kept: a KEEP of an
// earlier key posture still in force (docs/language.md section 4).
enum class Scope : std::uint8_t { Here, Keep, Kept };

// One level of the expansion stack: the macro call (or For loop) that
// produced a constraint, innermost first.
struct ExpansionFrame {
  std::string macro;  // "" for a For loop iteration
  SourceRange call;   // the `#name(...)` call or the `For` header
};

struct Constraint {
  ConstraintKind kind = ConstraintKind::Place;
  Scope scope = Scope::Here;
  std::variant<SiteRef, BoneVectorRef> subject;  // SiteRef for Place
  ExprId target;          // a Point for Place, a Direction for Orient
  SourceRange range;      // the statement
  std::vector<ExpansionFrame> expansion;
  // Filled by the dependency pass: the constraints this one's target reads
  // (static substitution) and whether it reads the posture being solved.
  std::vector<ConstraintId> depends_on;
  bool live = false;      // target reads a site or vector no constraint fixes
  ConstraintId origin;    // for Scope::Kept: the KEEP constraint it continues
};

// ------------------------------------------------------------------ timeline

struct KeyPosture {
  double duration = 0;                    // abstract time units
  SourceRange range;
  std::vector<ConstraintId> constraints;  // in dependency order (targets before readers)
};

struct Arc {
  SiteRef site;
  ExprId bulge;  // a Vector
  SourceRange range;
};

struct Transition {
  double duration = 0;
  double accel = 0;
  SourceRange range;
  std::vector<Arc> arcs;
  std::vector<ConstraintId> kept;  // KEEP constraints active during the transition
};

// ------------------------------------------------------------------ signs

struct DepBinding {
  std::string name;
  Type type = Type::Number;
  ExprId value;            // the bound value (default or override)
  SourceRange declared;    // the `DEP` declaration
  bool overridden = false;
  std::string override_source;  // "--dep", or the --deps JSON file
  bool used = false;
};

enum class Handedness : std::uint8_t { Right, Left };  // which side the strong hand is

// A sign translated from SiGML (docs/sigml.md): where it came from, and what
// the original carries that the Zebedee sign does not animate or translate.
struct ImportedFrom {
  SourceRange range;  // the `hamgestural_sign` element in the original file
  std::string gloss;
  std::vector<sigml::NonManualFeature> non_manual;
  std::vector<std::string> not_translated;  // "element `fingerplay`", ... (one per occurrence)
};

struct Sign {
  std::string name;
  SourceRange range;
  Handedness handedness = Handedness::Right;
  std::vector<DepBinding> deps;
  std::vector<KeyPosture> key_postures;  // key_postures.size() == transitions.size() + 1
  std::vector<Transition> transitions;   // transitions[i] joins key_postures[i] and [i+1]
  PerConstraint<Constraint> constraints;
  PerExpr<Expr> exprs;
  std::optional<ImportedFrom> imported;  // a sign read from a `.sigml` file

  const Expr& expr(ExprId id) const { return exprs[id]; }
  const Constraint& constraint(ConstraintId id) const { return constraints[id]; }
};

struct Module {
  std::vector<Sign> signs;
};

}  // namespace zebc::ir
