// The Zebedee abstract syntax tree: the parser's output, the input of macro
// expansion and semantic analysis. No ANTLR type appears here.
//
// Layout (Carbon's habit): a File owns two flat arrays, `exprs` and `stmts`;
// nodes refer to their children by typed ids (ExprId, StmtId) into them, so
// the tree is cheap to build, copy and walk, and nothing is a pointer.
// Top-level items, sequences, timeline elements and sections are plain
// values held by their parent.
//
// Every node carries the SourceRange of its text (half-open byte offsets into
// the file; a SourceManager turns them into lines and columns). Names keep
// their own range (`name_range`) for precise "unknown site" diagnostics.
//
// Names are stored as written, without their sigil: `@PA` -> "PA", `#wrench`
// -> "wrench", `$h` -> "h", `[loc]` -> "loc". Keywords are case-insensitive,
// names are case-sensitive as written.
//
// After a syntax error the tree is still well formed: a missing expression is
// an ErrorExpr, so later stages can walk it without checks (but zebc does not
// run them on a file with syntax errors).
//
// Walking: `std::visit` over `Expr::node` / `Stmt::node` / `Item`, e.g.
//
//   for (const ast::Item& item : file.items)
//     if (auto* seq = std::get_if<ast::Sequence>(&item))
//       for (const ast::TimelineElement& el : seq->timeline) ...
//
// The expression depth is bounded by the parser (256 levels), so recursive
// walkers are safe.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "frontend/source/index.h"
#include "frontend/source/indexed_vector.h"
#include "frontend/source/source_range.h"

namespace zebc::ast {

using ExprId = Index<struct ExprTag>;  // into File::exprs
using StmtId = Index<struct StmtTag>;  // into File::stmts

// The file's tables, and what a stage keeps beside them (the parser's depth per expression).
template <class T>
using PerExpr = IndexedVector<ExprTag, T>;
template <class T>
using PerStmt = IndexedVector<StmtTag, T>;

// ---------------------------------------------------------------- expressions

// `12`, `1.53` (a negative number is a NegExpr around a NumberExpr).
struct NumberExpr {
  double value = 0;
};
// A bare identifier: a size word (`small`), a hand (`s`, `w`, `l`, `r`), a
// direction (`UP`), or an alias name. Which one is decided by sema.
struct IdentExpr {
  std::string name;
};
// `@NAME` or `@NAME(args)`; `has_args` distinguishes `@PA()` from `@PA`.
struct SiteExpr {
  std::string name;
  SourceRange name_range;  // covers `@NAME`
  bool has_args = false;
  std::vector<ExprId> args;
};
enum class BoneVectorKind { Dir, Nrm, Plain };  // DIR!, NRM!, ! (same as DIR)
// `DIR!index($h,3)`, `NRM!palm(w)`, `!palm($h)`.
struct BoneVectorExpr {
  BoneVectorKind kind = BoneVectorKind::Plain;
  std::string bone;
  SourceRange bone_range;
  bool has_args = false;
  std::vector<ExprId> args;
};
// `<x, y, z>`.
struct VectorExpr {
  ExprId x, y, z;
};
// `<V | L>`: V's direction scaled to length L.
struct ScaledVectorExpr {
  ExprId vector, length;
};
// `[name]`: the value of a contextual dependency.
struct DepRefExpr {
  std::string name;
  SourceRange name_range;
};
// `$name`: a loop or macro variable.
struct VarRefExpr {
  std::string name;
};
enum class BinaryOp { Add, Sub, Mul };
struct BinaryExpr {
  BinaryOp op = BinaryOp::Add;
  ExprId lhs, rhs;
};
// `-x`.
struct NegExpr {
  ExprId operand;
};
// `(x)`: kept so ranges and the formatter see the parentheses.
struct ParenExpr {
  ExprId inner;
};
// What the parser put where an expression was missing or malformed.
struct ErrorExpr {};

using ExprNode = std::variant<NumberExpr, IdentExpr, SiteExpr, BoneVectorExpr, VectorExpr,
                              ScaledVectorExpr, DepRefExpr, VarRefExpr, BinaryExpr, NegExpr,
                              ParenExpr, ErrorExpr>;

struct Expr {
  SourceRange range;
  ExprNode node;
};

// ---------------------------------------------------------------- statements

// `Place site at point`.
struct PlaceStmt {
  ExprId site, point;
};
// `Orient vector along direction`.
struct OrientAlongStmt {
  ExprId vector, direction;
};
// `Orient vector _|_ direction`.
struct OrientPerpStmt {
  ExprId vector, direction;
};
// `#name(args)`.
struct CallStmt {
  std::string macro;
  SourceRange name_range;  // covers `#name`
  std::vector<ExprId> args;
};
// `For $var = v1, v2, ... body End`.
struct ForStmt {
  std::string var;
  SourceRange var_range;
  std::vector<ExprId> values;
  std::vector<StmtId> body;
};
// `name := expr` (also a sequence-level declaration, see Decl).
struct AliasStmt {
  std::string name;
  SourceRange name_range;
  ExprId value;
};
// `Accel k`.
struct AccelStmt {
  ExprId value;
};
// `Arc site : bulge`.
struct ArcStmt {
  ExprId site, bulge;
};

using StmtNode = std::variant<PlaceStmt, OrientAlongStmt, OrientPerpStmt, CallStmt, ForStmt,
                              AliasStmt, AccelStmt, ArcStmt>;

struct Stmt {
  SourceRange range;
  StmtNode node;
};

// ---------------------------------------------------------------- timeline

enum class SectionLabel { None, Keep, Here };

// A run of statements in a key posture, after an optional `KEEP:`/`HERE:`.
// Statements before any label form a section with label None (they are HERE
// constraints). `range` covers the label and the statements.
struct Section {
  SectionLabel label = SectionLabel::None;
  SourceRange label_range;  // invalid when label is None
  SourceRange range;
  std::vector<StmtId> stmts;
};

// `KEY_POSTURE(duration) { sections }`. The duration is any expression;
// sema checks it is a non-negative number.
struct KeyPosture {
  SourceRange range;
  ExprId duration;
  std::vector<Section> sections;
};

// `TRANSITION(duration) { stmts }`.
struct Transition {
  SourceRange range;
  ExprId duration;
  std::vector<StmtId> stmts;
};

// Key postures and transitions in source order; the parser accepts any
// order and sema checks the alternation.
using TimelineElement = std::variant<KeyPosture, Transition>;

// ---------------------------------------------------------------- declarations

// `DEP name = default`.
struct Dep {
  SourceRange range;
  std::string name;
  SourceRange name_range;
  ExprId value;
};

// A sequence-level declaration: a DEP, or an alias (a Stmt holding an
// AliasStmt, so aliases look the same wherever they are).
struct Decl {
  std::variant<Dep, StmtId> node;
};

// ---------------------------------------------------------------- items

// `USE "path"`.
struct Use {
  SourceRange range;
  std::string path;  // unescaped
  SourceRange path_range;
};

// `SEQUENCE "name" decls timeline End "name"?`.
struct Sequence {
  SourceRange range;
  std::string name;  // unescaped
  SourceRange name_range;
  std::vector<Decl> decls;
  std::vector<TimelineElement> timeline;
  std::optional<std::string> end_name;  // the string after `End`, if any
  SourceRange end_name_range;           // invalid when end_name is empty
};

struct Param {
  std::string name;  // without `$`
  SourceRange range;
};

// `MACRO name($a, $b) body End`.
struct Macro {
  SourceRange range;
  std::string name;
  SourceRange name_range;
  std::vector<Param> params;
  std::vector<StmtId> body;
};

using Item = std::variant<Use, Sequence, Macro>;

// ---------------------------------------------------------------- file

struct File {
  FileId file;
  SourceRange range;  // the whole file
  std::vector<Item> items;
  PerExpr<Expr> exprs;
  PerStmt<Stmt> stmts;

  const Expr& expr(ExprId id) const { return exprs[id]; }
  const Stmt& stmt(StmtId id) const { return stmts[id]; }
  ExprId add(Expr e) { return exprs.push_back(std::move(e)); }
  StmtId add(Stmt s) { return stmts.push_back(std::move(s)); }
};

// Node kind names as they appear in the JSON dump ("Place", "BoneVector", ...).
const char* kind_name(const ExprNode& node);
const char* kind_name(const StmtNode& node);

}  // namespace zebc::ast
