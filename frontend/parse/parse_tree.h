// A parse-tree node's children by kind, for the AST builder. The generated
// accessors (ctx->expr(), ctx->IDENT()) test every child with a
// dynamic_cast, which walks the class hierarchy and compares type names
// across the runtime's shared library: a quarter of a parse's instructions
// (callgrind). Here a child is a token when it is of one of the two
// terminal classes the ANTLR parser creates (TerminalNodeImpl, or
// ErrorNodeImpl in error recovery), else a rule context, whose rule its
// getRuleIndex() names: the same children, in the same order, as the
// generated accessors return.
#pragma once

#include <cstddef>
#include <typeinfo>
#include <vector>

#include "frontend/parse/antlr.h"

namespace zebc::parse::detail {

// The rule of each context class the builder asks for.
template <class Ctx>
constexpr std::size_t kRuleOf = 0;
#define ZEBC_RULE_OF(Class, Rule) \
  template <>                     \
  constexpr std::size_t kRuleOf<zebc_grammar::ZebedeeParser::Class> = zebc_grammar::ZebedeeParser::Rule;
ZEBC_RULE_OF(ItemContext, RuleItem)
ZEBC_RULE_OF(UseDeclContext, RuleUseDecl)
ZEBC_RULE_OF(SequenceContext, RuleSequence)
ZEBC_RULE_OF(SeqItemContext, RuleSeqItem)
ZEBC_RULE_OF(MacroContext, RuleMacro)
ZEBC_RULE_OF(ParamsContext, RuleParams)
ZEBC_RULE_OF(DepDeclContext, RuleDepDecl)
ZEBC_RULE_OF(AliasContext, RuleAlias)
ZEBC_RULE_OF(KeyPostureContext, RuleKeyPosture)
ZEBC_RULE_OF(TransitionContext, RuleTransition)
ZEBC_RULE_OF(StmtContext, RuleStmt)
ZEBC_RULE_OF(SectionLabelContext, RuleSectionLabel)
ZEBC_RULE_OF(ArgsContext, RuleArgs)
ZEBC_RULE_OF(ExprContext, RuleExpr)
ZEBC_RULE_OF(PrimaryContext, RulePrimary)
#undef ZEBC_RULE_OF

inline bool is_token(antlr4::tree::ParseTree* child) {
  const std::type_info& type = typeid(*child);
  return type == typeid(antlr4::tree::TerminalNodeImpl) || type == typeid(antlr4::tree::ErrorNodeImpl);
}

// The `i`th child of rule context class Ctx (or of one of its labelled
// alternatives), or null.
template <class Ctx>
Ctx* child(antlr4::ParserRuleContext* ctx, std::size_t i = 0) {
  for (antlr4::tree::ParseTree* c : ctx->children) {
    if (is_token(c)) continue;
    auto* rule = static_cast<antlr4::ParserRuleContext*>(c);
    if (rule->getRuleIndex() == kRuleOf<Ctx> && i-- == 0) return static_cast<Ctx*>(rule);
  }
  return nullptr;
}

template <class Ctx>
std::vector<Ctx*> children(antlr4::ParserRuleContext* ctx) {
  std::vector<Ctx*> out;
  for (antlr4::tree::ParseTree* c : ctx->children) {
    if (is_token(c)) continue;
    auto* rule = static_cast<antlr4::ParserRuleContext*>(c);
    if (rule->getRuleIndex() == kRuleOf<Ctx>) out.push_back(static_cast<Ctx*>(rule));
  }
  return out;
}

// The `i`th token child of type `type`, or null.
inline antlr4::tree::TerminalNode* token(antlr4::ParserRuleContext* ctx, std::size_t type, std::size_t i = 0) {
  for (antlr4::tree::ParseTree* c : ctx->children) {
    if (!is_token(c)) continue;
    auto* node = static_cast<antlr4::tree::TerminalNode*>(c);
    if (node->getSymbol()->getType() == type && i-- == 0) return node;
  }
  return nullptr;
}

inline std::vector<antlr4::tree::TerminalNode*> tokens(antlr4::ParserRuleContext* ctx, std::size_t type) {
  std::vector<antlr4::tree::TerminalNode*> out;
  for (antlr4::tree::ParseTree* c : ctx->children)
    if (is_token(c) && static_cast<antlr4::tree::TerminalNode*>(c)->getSymbol()->getType() == type)
      out.push_back(static_cast<antlr4::tree::TerminalNode*>(c));
  return out;
}

}  // namespace zebc::parse::detail
