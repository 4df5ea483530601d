// Internal to ir/sema: the state of lowering one file, shared by the
// expression evaluator (eval.cpp), the statement expander (expand.cpp) and the
// sequence lowering (sign.cpp). Not included outside this folder.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "frontend/ast/ast.h"
#include "frontend/diagnostics/engine.h"
#include "frontend/diagnostics/messages.h"

#include "frontend/load/loader.h"
#include "frontend/vocabulary/vocabulary.h"
#include "ir/ir.h"
#include "ir/sema/lower.h"

namespace zebc::sema {

// A typed value during lowering. Every type but Hand is an expression of the
// sign being built (`expr`, fresh: never shared); a Hand is just its side.
struct Value {
  ir::Type type = ir::Type::Number;
  ir::ExprId expr;
  ir::Side side = ir::Side::None;  // Hand only
  SourceRange range;               // where it was written
};

// The names in scope. Frames stack up: sign, section, For body, macro body;
// a macro frame is a barrier (hygiene: a macro body sees only its own names).
struct Frame {
  std::map<std::string, Value> variables;  // `$name` (For var, macro param)
  std::map<std::string, Value> aliases;    // `name := expr`
  std::set<std::string> poisoned;          // aliases whose value had an error (reported once)
  bool barrier = false;
};

// A macro definition and the file whose arrays its ids index.
struct MacroDef {
  const ast::File* file = nullptr;
  const ast::Macro* macro = nullptr;
};

// A parsed dependency override.
struct Override {
  std::string name;
  std::string source;              // "--dep" or the JSON file's path
  const ast::File* file = nullptr; // the parsed expression
  ast::ExprId expr;
  bool matched = false;            // some sign declares it
};

// Where statements are being expanded into.
enum class Block { KeyPosture, Transition };

class Lowerer {
 public:
  Lowerer(const LowerOptions& options, const vocabulary::Vocabulary& vocab, SourceManager& sources,
          diag::DiagnosticEngine& diags)
      : options_(options), vocab_(vocab), sources_(sources), diags_(diags) {}

  // Collects the macros of every loaded file (duplicates diagnosed).
  void collect_macros(const load::Program& program);
  // Lowers one SEQUENCE; nullopt if it had errors.
  std::optional<ir::Sign> lower_sequence(const ast::File& file, const ast::Sequence& seq);

  std::vector<Override> overrides;  // filled by lower.cpp before lowering

 private:
  // ---------------------------------------------------------- diagnostics (lowerer.cpp)
  // Reports `d` with one note per macro level of the expansion stack;
  // identical diagnostics (a For body repeated) are reported once.
  void report(diag::Diagnostic d);
  // Reports `d`, an unknown-name message at the name, adding the closest of
  // `candidates` (written with `sigil`) as a suggestion and a fix-it.
  void unknown(diag::Diagnostic d, const std::string& written, const std::vector<std::string>& candidates,
               const std::string& sigil);

  // ---------------------------------------------------------- expressions (eval.cpp)
  std::optional<Value> eval(ast::ExprId id);
  std::optional<Value> eval_ident(const ast::IdentExpr& e, SourceRange at);
  std::optional<Value> eval_vector(const ast::VectorExpr& e, SourceRange at);
  std::optional<Value> eval_scaled(const ast::ScaledVectorExpr& e, SourceRange at);
  std::optional<Value> eval_dep_ref(const ast::DepRefExpr& e, SourceRange at);
  std::optional<Value> eval_site(const ast::SiteExpr& e, SourceRange at);
  std::optional<Value> eval_bone(const ast::BoneVectorExpr& e, SourceRange at);
  std::optional<Value> eval_binary(const ast::BinaryExpr& e, SourceRange at);
  std::optional<Value> eval_neg(const ast::NegExpr& e, SourceRange at);
  // Arguments of a site or bone: the side and the phalanx (0 if none).
  bool eval_body_args(const std::vector<ast::ExprId>& args, const vocabulary::Entry& entry, const std::string& shown,
                      SourceRange at, ir::Side& side, std::uint8_t& phalanx);
  // `v` converted to `expected` (docs/language.md section 5 coercions) or a
  // TypeMismatch naming `what` ("the point of `Place`").
  std::optional<Value> coerce(Value v, ir::Type expected, const std::string& what);
  std::optional<double> constant_number(const Value& v, const std::string& what);
  const Value* lookup_variable(const std::string& name) const;
  const Value* lookup_alias(const std::string& name) const;
  bool alias_poisoned(const std::string& name) const;
  void bind_alias(const std::string& name, std::optional<Value> v);
  std::vector<std::string> names_in_scope(bool variables) const;

  // Expression construction over sign_.exprs, folding constants.
  ir::ExprId add(ir::Type type, ir::ExprNode node, SourceRange range);
  // An operator's node, folded to its value when its operands are constants.
  ir::ExprId add_folded(ir::Type type, ir::ExprNode node, SourceRange range);
  ir::ExprId copy(ir::ExprId id);  // a fresh deep copy
  Value fresh(const Value& v, SourceRange at);
  const ir::ConstNumber* as_number(ir::ExprId id) const;
  const ir::ConstVector* as_vector(ir::ExprId id) const;

  // ---------------------------------------------------------- statements (expand.cpp)
  void expand(const std::vector<ast::StmtId>& stmts, ir::Scope scope);
  void expand_stmt(ast::StmtId id, ir::Scope scope);
  // What a constraint's subject and target are, for a TypeMismatch ("the subject of `Place`").
  struct Roles {
    std::string subject, target;
  };
  // `Place` and `Orient`: subject and target evaluated, coerced, added.
  void expand_constraint(ir::ConstraintKind kind, ast::ExprId subject, ast::ExprId target, const Roles& roles,
                         SourceRange at, ir::Scope scope);
  void expand_accel(const ast::AccelStmt& accel, SourceRange at);
  void expand_arc(const ast::ArcStmt& arc, SourceRange at);
  void expand_call(const ast::CallStmt& call, SourceRange at, ir::Scope scope);
  void expand_for(const ast::ForStmt& loop, SourceRange at, ir::Scope scope);
  bool in_block(Block wanted, const char* what, SourceRange at);
  bool count_statement(SourceRange at, bool constraint);
  void add_constraint(ir::ConstraintKind kind, ir::Scope scope, Value subject, Value target, SourceRange at);

  // ---------------------------------------------------------- sequence (sign.cpp)
  void check_end_name(const ast::Sequence& seq);
  bool check_timeline(const ast::Sequence& seq);
  void declare(const ast::Sequence& seq);
  void declare_dep(const ast::Dep& dep);
  void apply_overrides(const ast::Dep& dep, ir::DepBinding& binding);
  std::optional<Value> eval_override(const Override& o);
  std::optional<double> duration(ast::ExprId id, SourceRange element);
  void compact();

  const LowerOptions& options_;
  const vocabulary::Vocabulary& vocab_;
  SourceManager& sources_;
  diag::DiagnosticEngine& diags_;
  std::map<std::string, MacroDef> macros_;

  // Per sequence.
  ir::Sign sign_;
  std::map<std::string, std::size_t> dep_index_;  // name -> sign_.deps index
  std::set<std::string> poisoned_deps_;           // DEPs whose default had an error
  std::vector<Frame> frames_;
  const ast::File* file_ = nullptr;          // whose ids are being read
  std::vector<ir::ExpansionFrame> stack_;    // outermost first
  std::size_t macro_depth_ = 0;
  Block block_ = Block::KeyPosture;
  ir::KeyPosture* key_posture_ = nullptr;    // being filled
  ir::Transition* transition_ = nullptr;
  std::size_t constraints_in_block_ = 0;
  std::size_t statements_in_block_ = 0;
  bool block_aborted_ = false;
  std::size_t errors_at_start_ = 0;
  std::set<std::string> reported_;           // dedup keys
};

}  // namespace zebc::sema
