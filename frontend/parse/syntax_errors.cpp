// Syntax error messages: ANTLR's recognition errors, reworded for Zebedee.
// "expected X, found Y"; when X is the closer of an open block and Y ends a
// block or the file, "expected `End` to close `For`" with a note at the
// opener.
#include <set>
#include <vector>

#include <fmt/format.h>

#include "frontend/parse/internal.h"

namespace zebc::parse::detail {
using P = ZebedeeParser;
namespace {

struct Opener {
  std::size_t closer;       // the token type that closes it
  antlr4::Token* token;     // where it was opened
  const char* name;         // how messages name it
};

// The innermost open construct whose closer is `closer_wanted(type)`.
std::vector<Opener> open_constructs(antlr4::ParserRuleContext* ctx) {
  std::vector<Opener> out;
  for (auto* c = ctx; c != nullptr; c = dynamic_cast<antlr4::ParserRuleContext*>(c->parent)) {
    if (auto* s = dynamic_cast<P::SequenceContext*>(c)) out.push_back({P::END, s->getStart(), "SEQUENCE"});
    else if (auto* m = dynamic_cast<P::MacroContext*>(c)) out.push_back({P::END, m->getStart(), "MACRO"});
    else if (auto* f = dynamic_cast<P::ForStmtContext*>(c)) out.push_back({P::END, f->getStart(), "For"});
    else if (auto* k = dynamic_cast<P::KeyPostureContext*>(c)) {
      if (k->LBRACE()) out.push_back({P::RBRACE, k->getStart(), "KEY_POSTURE"});
      else out.push_back({P::RPAREN, k->getStart(), "KEY_POSTURE("});
    } else if (auto* t = dynamic_cast<P::TransitionContext*>(c)) {
      if (t->LBRACE()) out.push_back({P::RBRACE, t->getStart(), "TRANSITION"});
      else out.push_back({P::RPAREN, t->getStart(), "TRANSITION("});
    } else if (auto* pe = dynamic_cast<P::ParenExprContext*>(c)) out.push_back({P::RPAREN, pe->getStart(), "("});
    else if (auto* se = dynamic_cast<P::SiteExprContext*>(c)) {
      if (se->LPAREN()) out.push_back({P::RPAREN, se->LPAREN()->getSymbol(), "("});
    } else if (auto* be = dynamic_cast<P::BoneVectorExprContext*>(c)) {
      if (be->LPAREN()) out.push_back({P::RPAREN, be->LPAREN()->getSymbol(), "("});
    } else if (auto* ce = dynamic_cast<P::CallStmtContext*>(c)) {
      if (ce->LPAREN()) out.push_back({P::RPAREN, ce->LPAREN()->getSymbol(), "("});
    } else if (dynamic_cast<P::VectorExprContext*>(c)) {
      out.push_back({P::GT, c->getStart(), "<"});
    } else if (dynamic_cast<P::DepRefExprContext*>(c)) {
      out.push_back({P::RBRACK, c->getStart(), "["});
    }
  }
  return out;
}

// Tokens before which a missing closer is the likely mistake: they close a
// block, or start a new item or statement. (A stray `)` is just stray.)
bool ends_something(std::size_t type) {
  switch (type) {
    case antlr4::Token::EOF:
    case P::END:
    case P::RBRACE:
    case P::PLACE:
    case P::ORIENT:
    case P::FOR:
    case P::MACRO_CALL:
    case P::ACCEL:
    case P::ARC:
    case P::DEP:
    case P::SEQUENCE:
    case P::MACRO:
    case P::USE:
    case P::KEY_POSTURE:
    case P::TRANSITION:
      return true;
    default:
      return false;
  }
}

std::string join_alternatives(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += (i + 1 == parts.size()) ? " or " : ", ";
    out += parts[i];
  }
  return out;
}

// "an expression", "a statement or `End`", "`,` or `>`"...
std::string describe(const antlr4::misc::IntervalSet& expected) {
  std::set<std::size_t> types;
  for (std::ptrdiff_t t : expected.toList()) types.insert(static_cast<std::size_t>(t));
  std::vector<std::string> parts;
  auto has = [&](std::size_t t) { return types.count(t) > 0; };
  auto take = [&](std::initializer_list<std::size_t> ts) {
    for (auto t : ts) types.erase(t);
  };
  bool statement = has(P::PLACE) && has(P::ORIENT);
  bool expression = has(P::NUMBER) && has(P::SITE);
  bool operators = has(P::PLUS) && has(P::STAR);
  if (has(P::SEQUENCE) && has(P::MACRO)) {
    parts.insert(parts.end(), {"`SEQUENCE`", "`MACRO`", "`USE`"});
    take({P::SEQUENCE, P::MACRO, P::USE});
  }
  if (statement) {
    parts.push_back("a statement");
    take({P::PLACE, P::ORIENT, P::MACRO_CALL, P::FOR, P::IDENT, P::ACCEL, P::ARC, P::KEEP, P::HERE});
  }
  if (expression) {
    parts.push_back("an expression");
    take({P::MINUS, P::NUMBER, P::IDENT, P::SITE, P::DIR_BANG, P::NRM_BANG, P::BANG, P::LT, P::LBRACK, P::VAR,
          P::LPAREN});
  }
  if (has(P::DEP) && has(P::KEY_POSTURE)) {
    parts.insert(parts.end(), {"`DEP`", "an alias", "`KEY_POSTURE`", "`TRANSITION`"});
    take({P::DEP, P::IDENT, P::KEY_POSTURE, P::TRANSITION});
  }
  // Operators can continue any expression; naming them is noise.
  if (operators && types.size() > 3) take({P::PLUS, P::MINUS, P::STAR});
  for (auto t : types) {
    parts.push_back(token_kind_name(t));
    if (parts.size() >= 6) break;
  }
  if (parts.empty()) return "something else";
  return join_alternatives(parts);
}

}  // namespace

std::string token_kind_name(std::size_t type) {
  switch (type) {
    case antlr4::Token::EOF: return "end of file";
    case P::USE: return "`USE`";
    case P::SEQUENCE: return "`SEQUENCE`";
    case P::END: return "`End`";
    case P::DEP: return "`DEP`";
    case P::MACRO: return "`MACRO`";
    case P::KEY_POSTURE: return "`KEY_POSTURE`";
    case P::TRANSITION: return "`TRANSITION`";
    case P::KEEP: return "`KEEP`";
    case P::HERE: return "`HERE`";
    case P::FOR: return "`For`";
    case P::PLACE: return "`Place`";
    case P::AT: return "`at`";
    case P::ORIENT: return "`Orient`";
    case P::ALONG: return "`along`";
    case P::ACCEL: return "`Accel`";
    case P::ARC: return "`Arc`";
    case P::DIR_BANG: return "`DIR!`";
    case P::NRM_BANG: return "`NRM!`";
    case P::SITE: return "a site";
    case P::MACRO_CALL: return "a macro call";
    case P::VAR: return "a variable";
    case P::IDENT: return "a name";
    case P::NUMBER: return "a number";
    case P::STRING: return "a string";
    case P::PERP: return "`_|_`";
    case P::ASSIGN: return "`:=`";
    case P::COLON: return "`:`";
    case P::EQ: return "`=`";
    case P::COMMA: return "`,`";
    case P::LPAREN: return "`(`";
    case P::RPAREN: return "`)`";
    case P::LBRACE: return "`{`";
    case P::RBRACE: return "`}`";
    case P::LBRACK: return "`[`";
    case P::RBRACK: return "`]`";
    case P::LT: return "`<`";
    case P::GT: return "`>`";
    case P::PIPE: return "`|`";
    case P::PLUS: return "`+`";
    case P::MINUS: return "`-`";
    case P::STAR: return "`*`";
    case P::BANG: return "`!`";
    default: return "a token";
  }
}

std::string found_text(const antlr4::Token* t, std::string_view source) {
  if (t == nullptr || t->getType() == antlr4::Token::EOF) return "end of file";
  std::size_t b = t->getStartIndex(), e = t->getStopIndex() + 1;
  if (b == INVALID_INDEX || b >= source.size() || e > source.size() || e <= b) return "a token";
  std::string_view text = source.substr(b, e - b);
  std::string out = "`";
  std::size_t n = 0;
  for (char c : text) {
    if (++n > 32) {
      out += "...";
      break;
    }
    out += c;
  }
  return out + "`";
}

SourceRange ErrorStrategy::token_range(antlr4::Token* t) const {
  if (t == nullptr || t->getType() == antlr4::Token::EOF) return reporter_.range(end_offset_, end_offset_);
  return reporter_.range(t, end_offset_);
}

void ErrorStrategy::expected_but_found(antlr4::Parser* p, antlr4::Token* found,
                                       const antlr4::misc::IntervalSet& expected, antlr4::ParserRuleContext* ctx) {
  std::string_view text = reporter_.text();
  SourceRange at = token_range(found);
  std::size_t type = found ? found->getType() : antlr4::Token::EOF;
  if (ctx == nullptr) ctx = p->getContext();

  if (type == P::KEEP || type == P::HERE) {
    bool in_kp = false;
    for (auto* c = ctx; c; c = dynamic_cast<antlr4::ParserRuleContext*>(c->parent))
      if (dynamic_cast<P::KeyPostureContext*>(c)) in_kp = true;
    if (!in_kp) {
      auto d = diag::msg::LabelOutside(at, type == P::KEEP ? "KEEP" : "HERE");
      d.note(diag::msg::LabelsGoInKeyPosture());
      reporter_.report(std::move(d));
      return;
    }
  }

  if (ends_something(type)) {
    for (const Opener& o : open_constructs(ctx)) {
      if (!expected.contains(static_cast<std::size_t>(o.closer))) continue;
      auto d = diag::msg::ExpectedToClose(at, token_kind_name(o.closer), o.name, found_text(found, text));
      d.note(diag::msg::StartedHere(o.name), reporter_.range(o.token, at.begin));
      reporter_.report(std::move(d));
      return;
    }
  }
  auto d = diag::msg::ExpectedFound(at, describe(expected), found_text(found, text));
  if (type == P::STRING && !expected.contains(static_cast<std::size_t>(P::STRING)))
    d.note(diag::msg::StringsAreNotExpressions());
  reporter_.report(std::move(d));
}

void ErrorStrategy::reportNoViableAlternative(antlr4::Parser* p, const antlr4::NoViableAltException& e) {
  auto* ctx = dynamic_cast<antlr4::ParserRuleContext*>(e.getCtx());
  expected_but_found(p, e.getOffendingToken(), e.getExpectedTokens(), ctx);
}

void ErrorStrategy::reportInputMismatch(antlr4::Parser* p, const antlr4::InputMismatchException& e) {
  auto* ctx = dynamic_cast<antlr4::ParserRuleContext*>(e.getCtx());
  expected_but_found(p, e.getOffendingToken(), e.getExpectedTokens(), ctx);
}

void ErrorStrategy::reportFailedPredicate(antlr4::Parser* p, const antlr4::FailedPredicateException& e) {
  // The grammar has no semantic predicates but left recursion's precedence
  // checks; treat as a generic mismatch.
  auto* ctx = dynamic_cast<antlr4::ParserRuleContext*>(e.getCtx());
  expected_but_found(p, e.getOffendingToken(), getExpectedTokens(p), ctx);
}

void ErrorStrategy::reportUnwantedToken(antlr4::Parser* p) {
  if (inErrorRecoveryMode(p)) return;
  beginErrorCondition(p);
  antlr4::Token* t = p->getCurrentToken();
  SourceRange at = token_range(t);
  std::size_t type = t->getType();
  antlr4::misc::IntervalSet expected = getExpectedTokens(p);
  bool closes = false;
  if (ends_something(type))
    for (const Opener& o : open_constructs(p->getContext()))
      if (expected.contains(static_cast<std::size_t>(o.closer))) closes = true;
  if (type == P::KEEP || type == P::HERE || closes) {
    expected_but_found(p, t, expected, p->getContext());
    return;
  }
  auto d = diag::msg::UnexpectedExpected(at, found_text(t, reporter_.text()), describe(expected));
  if (type == P::STRING) d.note(diag::msg::StringsAreNotExpressions());
  d.fixit({diag::FixIt::Kind::Remove, at, "", diag::msg::RemoveIt()});
  reporter_.report(std::move(d));
}

void ErrorStrategy::reportMissingToken(antlr4::Parser* p) {
  if (inErrorRecoveryMode(p)) return;
  beginErrorCondition(p);
  antlr4::Token* t = p->getCurrentToken();
  antlr4::misc::IntervalSet expected = getExpectedTokens(p);
  std::size_t type = t->getType();
  // A missing closer before a closing token gets the "to close" wording.
  if (ends_something(type)) {
    for (const Opener& o : open_constructs(p->getContext())) {
      if (!expected.contains(static_cast<std::size_t>(o.closer))) continue;
      expected_but_found(p, t, expected, p->getContext());
      return;
    }
  }
  SourceRange at = token_range(t);
  auto d = diag::msg::ExpectedFound(at, describe(expected), found_text(t, reporter_.text()));
  if (expected.size() == 1) {
    std::size_t want = static_cast<std::size_t>(expected.getMinElement());
    std::string lit = token_kind_name(want);
    if (lit.size() > 2 && lit.front() == '`')
      d.fixit({diag::FixIt::Kind::Insert, reporter_.range(at.begin, at.begin), lit.substr(1, lit.size() - 2) + " ",
               diag::msg::InsertToken(lit)});

  }
  reporter_.report(std::move(d));
}

}  // namespace zebc::parse::detail

namespace zebc::parse::detail {

antlr4::Token* ErrorStrategy::singleTokenDeletion(antlr4::Parser* p) {
  switch (p->getInputStream()->LA(1)) {
    case antlr4::Token::EOF:
    case P::RBRACE:
    case P::END:
    case P::USE:
    case P::SEQUENCE:
    case P::MACRO:
    case P::DEP:
    case P::KEY_POSTURE:
    case P::TRANSITION:
    case P::PLACE:
    case P::ORIENT:
    case P::FOR:
    case P::MACRO_CALL:
    case P::ACCEL:
    case P::ARC:
      return nullptr;
    default:
      break;
  }
  return DefaultErrorStrategy::singleTokenDeletion(p);
}

}  // namespace zebc::parse::detail
