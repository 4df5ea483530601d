// Parse tree -> AST. Also reports what the permissive grammar lets through:
// section labels outside a key posture, statements in the wrong kind of
// block, vectors without three components, declarations after the timeline,
// operator chains too long for recursive walkers.
#include <charconv>
#include <typeinfo>

#include <fmt/format.h>

#include "frontend/parse/internal.h"
#include "frontend/parse/parse_tree.h"

namespace zebc::parse::detail {
namespace {
using P = ZebedeeParser;

// Which block a statement list belongs to; decides what is allowed in it.
enum class Block { KeyPosture, Transition, Macro };

}  // namespace

class Builder {
 public:
  Builder(Reporter& r, std::size_t max_depth) : r_(r), max_depth_(max_depth) {
    file_.file = r_.file();
    file_.range = r_.range(0u, static_cast<std::uint32_t>(r_.text().size()));
  }

  void add(P::ItemContext* item) {
    if (item == nullptr) return;
    if (auto* u = child<P::UseDeclContext>(item)) file_.items.push_back(use(u));
    else if (auto* s = child<P::SequenceContext>(item)) file_.items.push_back(sequence(s));
    else if (auto* m = child<P::MacroContext>(item)) file_.items.push_back(macro(m));
  }

  ast::File finish() { return std::move(file_); }

 private:
  // ------------------------------------------------------------ alternatives

  // Which labelled alternative a context is. A failed dynamic_cast costs a
  // full walk of the class hierarchy (and string compares of type names
  // across the runtime's shared library), and the builder asked up to eight
  // per node: the alternative is first guessed from the start token (every
  // `stmt` and `primary` alternative begins with its own token), the guess
  // checked with one cast, and only an unexpected context (error recovery)
  // tries them all.
  // The generated alternative classes have no subclasses, so comparing the
  // exact type is the same test as a dynamic_cast, and much cheaper.
  template <class Alt, class Ctx>
  static bool is(Ctx* ctx) {
    return typeid(*ctx) == typeid(Alt);
  }
  static std::size_t start_type(antlr4::ParserRuleContext* ctx) {
    antlr4::Token* t = ctx->getStart();
    return t == nullptr ? antlr4::Token::INVALID_TYPE : t->getType();
  }

  enum class StmtAlt { Label, Place, Orient, Call, For, Alias, Accel, Arc, None };
  static StmtAlt stmt_alt(P::StmtContext* ctx) {
    StmtAlt guess = StmtAlt::None;
    switch (start_type(ctx)) {
      case P::KEEP: case P::HERE: guess = StmtAlt::Label; break;
      case P::PLACE: guess = StmtAlt::Place; break;
      case P::ORIENT: guess = StmtAlt::Orient; break;
      case P::MACRO_CALL: guess = StmtAlt::Call; break;
      case P::FOR: guess = StmtAlt::For; break;
      case P::IDENT: guess = StmtAlt::Alias; break;
      case P::ACCEL: guess = StmtAlt::Accel; break;
      case P::ARC: guess = StmtAlt::Arc; break;
      default: break;
    }
    if (guess != StmtAlt::None && stmt_is(ctx, guess)) return guess;
    for (auto alt : {StmtAlt::Label, StmtAlt::Place, StmtAlt::Orient, StmtAlt::Call, StmtAlt::For, StmtAlt::Alias,
                     StmtAlt::Accel, StmtAlt::Arc})
      if (alt != guess && stmt_is(ctx, alt)) return alt;
    return StmtAlt::None;
  }
  static bool stmt_is(P::StmtContext* ctx, StmtAlt alt) {
    switch (alt) {
      case StmtAlt::Label: return is<P::LabelStmtContext>(ctx);
      case StmtAlt::Place: return is<P::PlaceStmtContext>(ctx);
      case StmtAlt::Orient: return is<P::OrientStmtContext>(ctx);
      case StmtAlt::Call: return is<P::CallStmtContext>(ctx);
      case StmtAlt::For: return is<P::ForStmtContext>(ctx);
      case StmtAlt::Alias: return is<P::AliasStmtContext>(ctx);
      case StmtAlt::Accel: return is<P::AccelStmtContext>(ctx);
      case StmtAlt::Arc: return is<P::ArcStmtContext>(ctx);
      case StmtAlt::None: break;
    }
    return false;
  }

  // `expr`: a binary node has three children (its left operand starts it, so
  // the start token says nothing); the operator is the middle one.
  enum class ExprAlt { Neg, Mul, Add, Primary, None };
  static ExprAlt expr_alt(P::ExprContext* ctx) {
    ExprAlt guess = ExprAlt::None;
    if (ctx->children.size() == 1) {
      guess = ExprAlt::Primary;
    } else if (ctx->children.size() == 3) {
      antlr4::tree::ParseTree* op = ctx->children[1];
      if (is_token(op))
        guess = static_cast<antlr4::tree::TerminalNode*>(op)->getSymbol()->getType() == P::STAR ? ExprAlt::Mul
                                                                                                 : ExprAlt::Add;
    } else if (start_type(ctx) == P::MINUS) {
      guess = ExprAlt::Neg;
    }
    if (guess != ExprAlt::None && expr_is(ctx, guess)) return guess;
    for (auto alt : {ExprAlt::Neg, ExprAlt::Mul, ExprAlt::Add, ExprAlt::Primary})
      if (alt != guess && expr_is(ctx, alt)) return alt;
    return ExprAlt::None;
  }
  static bool expr_is(P::ExprContext* ctx, ExprAlt alt) {
    switch (alt) {
      case ExprAlt::Neg: return is<P::NegExprContext>(ctx);
      case ExprAlt::Mul: return is<P::MulExprContext>(ctx);
      case ExprAlt::Add: return is<P::AddExprContext>(ctx);
      case ExprAlt::Primary: return is<P::PrimaryExprContext>(ctx);
      case ExprAlt::None: break;
    }
    return false;
  }

  enum class PrimaryAlt { Number, Ident, Site, BoneVector, Vector, DepRef, VarRef, Paren, None };
  static PrimaryAlt primary_alt(P::PrimaryContext* ctx) {
    PrimaryAlt guess = PrimaryAlt::None;
    switch (start_type(ctx)) {
      case P::NUMBER: guess = PrimaryAlt::Number; break;
      case P::IDENT: guess = PrimaryAlt::Ident; break;
      case P::SITE: guess = PrimaryAlt::Site; break;
      case P::DIR_BANG: case P::NRM_BANG: case P::BANG: guess = PrimaryAlt::BoneVector; break;
      case P::LT: guess = PrimaryAlt::Vector; break;
      case P::LBRACK: guess = PrimaryAlt::DepRef; break;
      case P::VAR: guess = PrimaryAlt::VarRef; break;
      case P::LPAREN: guess = PrimaryAlt::Paren; break;
      default: break;
    }
    if (guess != PrimaryAlt::None && primary_is(ctx, guess)) return guess;
    for (auto alt : {PrimaryAlt::Number, PrimaryAlt::Ident, PrimaryAlt::Site, PrimaryAlt::BoneVector,
                     PrimaryAlt::Vector, PrimaryAlt::DepRef, PrimaryAlt::VarRef, PrimaryAlt::Paren})
      if (alt != guess && primary_is(ctx, alt)) return alt;
    return PrimaryAlt::None;
  }
  static bool primary_is(P::PrimaryContext* ctx, PrimaryAlt alt) {
    switch (alt) {
      case PrimaryAlt::Number: return is<P::NumberExprContext>(ctx);
      case PrimaryAlt::Ident: return is<P::IdentExprContext>(ctx);
      case PrimaryAlt::Site: return is<P::SiteExprContext>(ctx);
      case PrimaryAlt::BoneVector: return is<P::BoneVectorExprContext>(ctx);
      case PrimaryAlt::Vector: return is<P::VectorExprContext>(ctx);
      case PrimaryAlt::DepRef: return is<P::DepRefExprContext>(ctx);
      case PrimaryAlt::VarRef: return is<P::VarRefExprContext>(ctx);
      case PrimaryAlt::Paren: return is<P::ParenExprContext>(ctx);
      case PrimaryAlt::None: break;
    }
    return false;
  }

  // ------------------------------------------------------------ ranges, text

  SourceRange range(antlr4::tree::TerminalNode* n, std::uint32_t fallback) const {
    return r_.range(n ? n->getSymbol() : nullptr, fallback);
  }
  SourceRange range(antlr4::ParserRuleContext* ctx) const {
    if (ctx == nullptr || ctx->getStart() == nullptr) return r_.range(0u, 0u);
    SourceRange b = r_.range(ctx->getStart(), static_cast<std::uint32_t>(r_.text().size()));
    antlr4::Token* stop = ctx->getStop();
    if (stop == nullptr || stop->getStopIndex() == INVALID_INDEX || stop->getStartIndex() == INVALID_INDEX ||
        stop->getType() == antlr4::Token::EOF || stop->getStopIndex() + 1 <= b.begin)
      return b.begin == b.end ? b : r_.range(b.begin, b.end);
    return r_.range(b.begin, static_cast<std::uint32_t>(stop->getStopIndex() + 1));
  }
  std::string_view text(SourceRange range) const { return r_.text().substr(range.begin, range.size()); }
  std::string text(antlr4::tree::TerminalNode* n) const {
    if (n == nullptr) return "";
    return std::string(text(r_.range(n->getSymbol(), 0)));
  }
  // A name after its sigil (`@PA` -> "PA").
  std::string sigil_name(antlr4::tree::TerminalNode* n) const {
    std::string t = text(n);
    return t.empty() ? t : t.substr(1);
  }
  // A string literal's value: quotes removed, `\x` -> `x`.
  std::string string_value(antlr4::tree::TerminalNode* n) const {
    std::string t = text(n);
    std::string out;
    std::size_t end = t.size();
    if (end >= 2 && t.back() == '"') --end;
    for (std::size_t i = 1; i < end; ++i) {
      if (t[i] == '\\' && i + 1 < end) ++i;
      out += t[i];
    }
    return out;
  }

  // ------------------------------------------------------------ items

  ast::Use use(P::UseDeclContext* ctx) {
    ast::Use u;
    u.range = range(ctx);
    u.path = string_value(token(ctx, P::STRING));
    u.path_range = range(token(ctx, P::STRING), u.range.end);
    return u;
  }

  ast::Sequence sequence(P::SequenceContext* ctx) {
    ast::Sequence s;
    s.range = range(ctx);
    auto strings = tokens(ctx, P::STRING);
    if (!strings.empty()) {
      s.name = string_value(strings[0]);
      s.name_range = range(strings[0], s.range.begin);
    }
    if (strings.size() > 1) {
      s.end_name = string_value(strings[1]);
      s.end_name_range = range(strings[1], s.range.end);
    }
    for (auto* item : children<P::SeqItemContext>(ctx)) {
      if (item == nullptr) continue;
      if (auto* d = child<P::DepDeclContext>(item)) {
        if (!s.timeline.empty()) late_declaration(range(d), "`DEP`");
        ast::Decl decl;
        decl.node.emplace<ast::Dep>(dep(d));
        s.decls.push_back(std::move(decl));
      } else if (auto* a = child<P::AliasContext>(item)) {
        if (!s.timeline.empty()) late_declaration(range(a), "alias");
        ast::Decl decl;
        decl.node.emplace<ast::StmtId>(alias(a));
        s.decls.push_back(std::move(decl));
      } else if (auto* k = child<P::KeyPostureContext>(item)) {
        s.timeline.emplace_back(key_posture(k));
      } else if (auto* t = child<P::TransitionContext>(item)) {
        s.timeline.emplace_back(transition(t));
      }
    }
    return s;
  }

  void late_declaration(SourceRange at, const char* what) {
    auto d = diag::msg::DeclaredAfterTimeline(at, what);
    d.note(diag::msg::DeclarationsGoFirst());
    r_.report(std::move(d));
  }

  ast::Macro macro(P::MacroContext* ctx) {
    ast::Macro m;
    m.range = range(ctx);
    m.name = text(token(ctx, P::IDENT));
    m.name_range = range(token(ctx, P::IDENT), m.range.begin);
    if (auto* ps = child<P::ParamsContext>(ctx))
      for (auto* v : tokens(ps, P::VAR)) m.params.push_back({sigil_name(v), range(v, m.range.begin)});
    m.body = stmts(children<P::StmtContext>(ctx), Block::Macro, false);
    return m;
  }

  ast::Dep dep(P::DepDeclContext* ctx) {
    ast::Dep d;
    d.range = range(ctx);
    d.name = text(token(ctx, P::IDENT));
    d.name_range = range(token(ctx, P::IDENT), d.range.begin);
    d.value = expr(child<P::ExprContext>(ctx), d.range.end);
    return d;
  }

  ast::StmtId alias(P::AliasContext* ctx) {
    ast::AliasStmt a;
    SourceRange at = range(ctx);
    a.name = text(token(ctx, P::IDENT));
    a.name_range = range(token(ctx, P::IDENT), at.begin);
    a.value = expr(child<P::ExprContext>(ctx), at.end);
    return file_.add(ast::Stmt{at, std::move(a)});
  }

  // ------------------------------------------------------------ timeline

  ast::KeyPosture key_posture(P::KeyPostureContext* ctx) {
    ast::KeyPosture k;
    k.range = range(ctx);
    k.duration = expr(child<P::ExprContext>(ctx), k.range.begin);
    ast::Section current;
    bool any = false;
    auto close = [&] {
      if (any) k.sections.push_back(std::move(current));
      current = ast::Section{};
      any = false;
    };
    for (auto* st : children<P::StmtContext>(ctx)) {
      if (st != nullptr && stmt_alt(st) == StmtAlt::Label) {
        auto* l = static_cast<P::LabelStmtContext*>(st);
        close();
        auto* label = child<P::SectionLabelContext>(l);
        current.label = (label && token(label, P::KEEP)) ? ast::SectionLabel::Keep : ast::SectionLabel::Here;
        current.label_range = range(label);
        current.range = current.label_range;
        any = true;
        continue;
      }
      auto id = stmt(st, Block::KeyPosture, true);
      if (!id) continue;
      if (!any) current.range = file_.stmt(*id).range;
      current.range = ast_join(current.range, file_.stmt(*id).range);
      current.stmts.push_back(*id);
      any = true;
    }
    close();
    return k;
  }

  static SourceRange ast_join(SourceRange a, SourceRange b) { return SourceRange::join(a, b); }

  ast::Transition transition(P::TransitionContext* ctx) {
    ast::Transition t;
    t.range = range(ctx);
    t.duration = expr(child<P::ExprContext>(ctx), t.range.begin);
    t.stmts = stmts(children<P::StmtContext>(ctx), Block::Transition, false);
    return t;
  }

  // ------------------------------------------------------------ statements

  std::vector<ast::StmtId> stmts(const std::vector<P::StmtContext*>& list, Block block, bool top_of_key_posture) {
    std::vector<ast::StmtId> out;
    for (auto* st : list)
      if (auto id = stmt(st, block, top_of_key_posture)) out.push_back(*id);
    return out;
  }

  void not_allowed(SourceRange at, const char* what, Block block) {
    auto d = block == Block::Transition ? diag::msg::NotAllowedInTransition(at, what)
                                        : diag::msg::OnlyInTransition(at, what);
    d.note(block == Block::Transition ? diag::msg::TransitionHolds() : diag::msg::KeyPostureHolds());
    r_.report(std::move(d));
  }

  // A section label is parsed anywhere a statement is, to say where it goes.
  void misplaced_label(P::LabelStmtContext* l, SourceRange at, Block block, bool top_of_key_posture) {
    auto* label = child<P::SectionLabelContext>(l);
    bool keep = label && token(label, P::KEEP);
    auto d = diag::msg::LabelOutside(at, keep ? "KEEP" : "HERE");
    d.note(top_of_key_posture || block != Block::KeyPosture ? diag::msg::LabelsGoInKeyPosture()
                                                            : diag::msg::LabelNotInFor());
    r_.report(std::move(d));
  }

  ast::StmtId call_stmt(P::CallStmtContext* c, SourceRange at) {
    ast::CallStmt s;
    s.macro = sigil_name(token(c, P::MACRO_CALL));
    s.name_range = range(token(c, P::MACRO_CALL), at.begin);
    s.args = args(child<P::ArgsContext>(c));
    return file_.add(ast::Stmt{at, std::move(s)});
  }

  ast::StmtId for_stmt(P::ForStmtContext* c, SourceRange at, Block block) {
    ast::ForStmt s;
    s.var = sigil_name(token(c, P::VAR));
    s.var_range = range(token(c, P::VAR), at.begin);
    for (auto* e : children<P::ExprContext>(c)) s.values.push_back(expr(e, at.end));
    s.body = stmts(children<P::StmtContext>(c), block, false);
    return file_.add(ast::Stmt{at, std::move(s)});
  }

  std::optional<ast::StmtId> stmt(P::StmtContext* ctx, Block block, bool top_of_key_posture) {
    if (ctx == nullptr) return std::nullopt;
    SourceRange at = range(ctx);
    auto two = [&](auto* c, ast::ExprId& a, ast::ExprId& b) {
      a = expr(child<P::ExprContext>(c, 0), at.end);
      b = expr(child<P::ExprContext>(c, 1), at.end);
    };
    const StmtAlt alt = stmt_alt(ctx);
    if (alt == StmtAlt::Label) {
      misplaced_label(static_cast<P::LabelStmtContext*>(ctx), at, block, top_of_key_posture);
      return std::nullopt;
    }
    if (alt == StmtAlt::Place) {
      auto* c = static_cast<P::PlaceStmtContext*>(ctx);
      if (block == Block::Transition) not_allowed(at, "`Place`", block);
      ast::PlaceStmt s;
      two(c, s.site, s.point);
      return file_.add(ast::Stmt{at, s});
    }
    if (alt == StmtAlt::Orient) {
      auto* c = static_cast<P::OrientStmtContext*>(ctx);
      if (block == Block::Transition) not_allowed(at, "`Orient`", block);
      ast::ExprId vector, direction;
      two(c, vector, direction);
      if (c->rel && c->rel->getType() == P::PERP)
        return file_.add(ast::Stmt{at, ast::OrientPerpStmt{vector, direction}});
      return file_.add(ast::Stmt{at, ast::OrientAlongStmt{vector, direction}});
    }
    if (alt == StmtAlt::Call) return call_stmt(static_cast<P::CallStmtContext*>(ctx), at);
    if (alt == StmtAlt::For) return for_stmt(static_cast<P::ForStmtContext*>(ctx), at, block);
    if (alt == StmtAlt::Alias) {
      auto* c = static_cast<P::AliasStmtContext*>(ctx);
      if (block == Block::Transition) not_allowed(at, "an alias", block);
      auto* a = child<P::AliasContext>(c);
      if (a == nullptr) return std::nullopt;
      return alias(a);
    }
    if (alt == StmtAlt::Accel) {
      auto* c = static_cast<P::AccelStmtContext*>(ctx);
      if (block == Block::KeyPosture) not_allowed(at, "`Accel`", block);
      return file_.add(ast::Stmt{at, ast::AccelStmt{expr(child<P::ExprContext>(c), at.end)}});
    }
    if (alt == StmtAlt::Arc) {
      auto* c = static_cast<P::ArcStmtContext*>(ctx);
      if (block == Block::KeyPosture) not_allowed(at, "`Arc`", block);
      ast::ArcStmt s;
      two(c, s.site, s.bulge);
      return file_.add(ast::Stmt{at, s});
    }
    return std::nullopt;  // a statement the parser could not even start
  }

  // ------------------------------------------------------------ expressions

  std::vector<ast::ExprId> args(P::ArgsContext* ctx) {
    std::vector<ast::ExprId> out;
    if (ctx == nullptr) return out;
    SourceRange at = range(ctx);
    for (auto* e : children<P::ExprContext>(ctx)) out.push_back(expr(e, at.end));
    return out;
  }

  ast::ExprId add(SourceRange at, ast::ExprNode node, std::size_t depth) {
    auto id = file_.add(ast::Expr{at, std::move(node)});
    depth_.push_back(static_cast<std::uint32_t>(depth));
    return id;
  }
  std::size_t depth(ast::ExprId id) const { return depth_[id]; }
  ast::ExprId error_expr(std::uint32_t at) { return add(r_.range(at, at), ast::ErrorExpr{}, 1); }

  // Guards recursive walkers downstream: an expression deeper than the limit
  // (a long operator chain; brackets were checked on the tokens) becomes an
  // ErrorExpr after one diagnostic.
  ast::ExprId checked(ast::ExprId id) {
    if (depth(id) <= max_depth_) return id;
    SourceRange at = file_.expr(id).range;
    if (!reported_depth_) {
      reported_depth_ = true;
      r_.report(diag::msg::ExpressionTooDeep(r_.range(at.begin, at.begin + 1), max_depth_, depth(id) - 1));
    }
    return add(at, ast::ErrorExpr{}, 1);
  }

  // `fallback`: where a missing expression is reported to be.
  ast::ExprId expr(P::ExprContext* ctx, std::uint32_t fallback) {
    if (ctx == nullptr) return error_expr(fallback);
    // Binary chains are left-deep in the parse tree: walk the left spine
    // iteratively so a long chain cannot overflow the stack here.
    std::vector<P::ExprContext*> spine;
    P::ExprContext* leftmost = ctx;
    std::vector<ExprAlt> spine_alts;
    ExprAlt leftmost_alt = expr_alt(leftmost);
    while (leftmost_alt == ExprAlt::Add || leftmost_alt == ExprAlt::Mul) {
      spine.push_back(leftmost);
      spine_alts.push_back(leftmost_alt);
      leftmost = child<P::ExprContext>(leftmost, 0);
      if (leftmost == nullptr) break;
      leftmost_alt = expr_alt(leftmost);
    }
    ast::ExprId acc = leftmost ? unary(leftmost, leftmost_alt, fallback) : error_expr(fallback);
    for (std::size_t i = spine.size(); i-- > 0;) {
      P::ExprContext* node = spine[i];
      SourceRange at = range(node);
      ast::BinaryOp op = ast::BinaryOp::Mul;
      if (spine_alts[i] == ExprAlt::Add) {
        auto* a = static_cast<P::AddExprContext*>(node);
        op = (a->op && a->op->getType() == P::MINUS) ? ast::BinaryOp::Sub : ast::BinaryOp::Add;
      }
      ast::ExprId rhs = expr(child<P::ExprContext>(node, 1), at.end);
      std::size_t d = std::max(depth(acc), depth(rhs)) + 1;
      acc = add(at, ast::BinaryExpr{op, acc, rhs}, d);
    }
    return checked(acc);
  }

  ast::ExprId unary(P::ExprContext* ctx, ExprAlt alt, std::uint32_t fallback) {
    SourceRange at = range(ctx);
    if (alt == ExprAlt::Neg) {
      ast::ExprId operand = expr(child<P::ExprContext>(ctx), at.end);
      return add(at, ast::NegExpr{operand}, depth(operand) + 1);
    }
    if (alt == ExprAlt::Primary) return primary(child<P::PrimaryContext>(ctx), fallback);
    if (alt == ExprAlt::Add || alt == ExprAlt::Mul) return expr(ctx, fallback);
    return error_expr(at.begin);
  }

  std::size_t max_depth_of(const std::vector<ast::ExprId>& ids) const {
    std::size_t d = 0;
    for (auto id : ids) d = std::max(d, depth(id));
    return d;
  }

  // `DIR!bone(args)`, `NRM!bone(args)` or `!bone(args)`.
  ast::ExprId bone_vector(P::BoneVectorExprContext* c, SourceRange at) {
    ast::BoneVectorExpr b;
    std::size_t k = c->kind ? c->kind->getType() : static_cast<std::size_t>(P::BANG);
    b.kind = k == P::DIR_BANG ? ast::BoneVectorKind::Dir
             : k == P::NRM_BANG ? ast::BoneVectorKind::Nrm
                                : ast::BoneVectorKind::Plain;
    b.bone = text(token(c, P::IDENT));
    b.bone_range = range(token(c, P::IDENT), at.end);
    b.has_args = token(c, P::LPAREN) != nullptr;
    b.args = args(child<P::ArgsContext>(c));
    std::size_t d = max_depth_of(b.args) + 1;
    return add(at, std::move(b), d);
  }

  // `<V | L>`, or `<x, y, z>` (a vector of another arity is reported and
  // padded, so that lowering sees three components).
  ast::ExprId vector(P::VectorExprContext* c, SourceRange at) {
    if (token(c, P::PIPE) != nullptr) {
      ast::ExprId v = expr(child<P::ExprContext>(c, 0), at.end), l = expr(child<P::ExprContext>(c, 1), at.end);
      return add(at, ast::ScaledVectorExpr{v, l}, std::max(depth(v), depth(l)) + 1);
    }
    std::vector<ast::ExprId> xs;
    for (auto* e : children<P::ExprContext>(c)) xs.push_back(expr(e, at.end));
    if (xs.size() != 3 && token(c, P::GT) != nullptr && c->exception == nullptr) {
      auto d = diag::msg::VectorComponents(at, xs.size(), xs.size() == 1 ? "" : "s");
      d.note(diag::msg::WriteVector());
      r_.report(std::move(d));
    }
    while (xs.size() < 3) xs.push_back(error_expr(at.end));
    return add(at, ast::VectorExpr{xs[0], xs[1], xs[2]}, max_depth_of(xs) + 1);
  }

  ast::ExprId primary(P::PrimaryContext* ctx, std::uint32_t fallback) {
    if (ctx == nullptr) return error_expr(fallback);
    SourceRange at = range(ctx);
    const PrimaryAlt alt = primary_alt(ctx);
    if (alt == PrimaryAlt::Number) {
      auto* c = static_cast<P::NumberExprContext*>(ctx);
      std::string_view t = text(range(token(c, P::NUMBER), at.begin));
      double v = 0;
      std::from_chars(t.data(), t.data() + t.size(), v);
      return add(at, ast::NumberExpr{v}, 1);
    }
    if (alt == PrimaryAlt::Ident)
      return add(at, ast::IdentExpr{text(token(ctx, P::IDENT))}, 1);
    if (alt == PrimaryAlt::Site) {
      auto* c = static_cast<P::SiteExprContext*>(ctx);
      ast::SiteExpr s;
      s.name = sigil_name(token(c, P::SITE));
      s.name_range = range(token(c, P::SITE), at.begin);
      s.has_args = token(c, P::LPAREN) != nullptr;
      s.args = args(child<P::ArgsContext>(c));
      std::size_t d = max_depth_of(s.args) + 1;
      return add(at, std::move(s), d);
    }
    if (alt == PrimaryAlt::BoneVector) return bone_vector(static_cast<P::BoneVectorExprContext*>(ctx), at);
    if (alt == PrimaryAlt::Vector) return vector(static_cast<P::VectorExprContext*>(ctx), at);
    if (alt == PrimaryAlt::DepRef) {
      auto* c = static_cast<P::DepRefExprContext*>(ctx);
      return add(at, ast::DepRefExpr{text(token(c, P::IDENT)), range(token(c, P::IDENT), at.begin)}, 1);
    }
    if (alt == PrimaryAlt::VarRef)
      return add(at, ast::VarRefExpr{sigil_name(token(ctx, P::VAR))}, 1);
    if (alt == PrimaryAlt::Paren) {
      auto* c = static_cast<P::ParenExprContext*>(ctx);
      ast::ExprId inner = expr(child<P::ExprContext>(c), at.end);
      return add(at, ast::ParenExpr{inner}, depth(inner) + 1);
    }
    return error_expr(at.begin);
  }

  Reporter& r_;
  std::size_t max_depth_;
  ast::File file_;
  ast::PerExpr<std::uint32_t> depth_;  // per expression, parallel to file_.exprs
  bool reported_depth_ = false;
};

AstBuilder::AstBuilder(Reporter& reporter, std::size_t max_depth)
    : builder_(std::make_unique<Builder>(reporter, max_depth)) {}
AstBuilder::~AstBuilder() = default;
void AstBuilder::add(ZebedeeParser::ItemContext* item) { builder_->add(item); }
ast::File AstBuilder::finish() { return builder_->finish(); }

ast::File build_ast(ZebedeeParser::FileContext* tree, Reporter& reporter, std::size_t max_depth) {
  AstBuilder b(reporter, max_depth);
  if (tree != nullptr)
    for (auto* item : children<P::ItemContext>(tree)) b.add(item);
  return b.finish();
}

}  // namespace zebc::parse::detail
