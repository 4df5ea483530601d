// The operator-chain pre-scan, on the raw token list. A binary chain is
// left-deep in the parse tree: `a + b + ... + z` with n operators nests n
// levels, which the AST builder refuses past the limit (ast_builder.cpp,
// `checked`). A generated file can chain hundreds of thousands of terms, and
// building its parse tree only to refuse it was most of what checking such a
// file cost (a second of parse tree for 200,000 terms, bench/parse_bench).
// So a chain that is certainly too deep is refused here, before parsing,
// as brackets nested too deep are (check_depth).
//
// Certainly: `n` additive operators of one chain make a spine of n nodes,
// and `n` products of one term another, so either count reaching the limit
// means the expression nests deeper than it. Mixed depths (a deep operand
// in a long chain) stay for the AST builder, which measures them exactly.
#include <algorithm>

#include "frontend/parse/internal.h"

namespace zebc::parse::detail {
namespace {

// How a bracket was opened, which says what follows once it closes.
enum class Opened { Operand, Arguments, Other };

// One chain at one bracket level: what the next token may be, and the
// operators seen so far.
struct Chain {
  Opened opened = Opened::Other;
  bool after_operand = false;  // an operator may follow (else an operand)
  bool takes_arguments = false;  // the operand is a site or a bone vector: `(` continues it
  bool named_vector = false;     // after `!`, `DIR!` or `NRM!`: the bone's name comes next
  const antlr4::Token* first = nullptr;  // where the chain starts
  std::size_t sums = 0, products = 0;
  std::size_t term_products = 0, longest_term = 0;  // products of the current term, of the longest one

  std::size_t operators() const { return sums + products; }
  bool too_deep(std::size_t max_depth) const {
    return sums >= max_depth || std::max(term_products, longest_term) >= max_depth;
  }
};

bool is_operand(std::size_t type) {
  return type == ZebedeeLexer::NUMBER || type == ZebedeeLexer::IDENT || type == ZebedeeLexer::VAR ||
         type == ZebedeeLexer::SITE;
}

bool is_bracket(std::size_t type) {
  return type == ZebedeeLexer::LPAREN || type == ZebedeeLexer::LT || type == ZebedeeLexer::LBRACK ||
         type == ZebedeeLexer::LBRACE;
}

bool is_closing(std::size_t type) {
  return type == ZebedeeLexer::RPAREN || type == ZebedeeLexer::GT || type == ZebedeeLexer::RBRACK ||
         type == ZebedeeLexer::RBRACE;
}

bool is_bone_vector(std::size_t type) {
  return type == ZebedeeLexer::BANG || type == ZebedeeLexer::DIR_BANG || type == ZebedeeLexer::NRM_BANG;
}

class ChainScan {
 public:
  ChainScan(std::size_t max_depth, Reporter& r) : max_depth_(max_depth), r_(r) { levels_.emplace_back(); }

  // False (after reporting) at the first chain too deep.
  bool add(const antlr4::Token* t) {
    const std::size_t type = t->getType();
    if (is_closing(type)) return close();
    Chain& c = levels_.back();
    if (c.after_operand && continues(c, type)) return true;
    if (c.after_operand && !end(c)) return false;
    if (!starts_operand(c, t, type)) return end(c);
    return true;
  }

  bool finish() {
    for (Chain& c : levels_)
      if (!end(c)) return false;
    return true;
  }

 private:
  // After an operand: an operator, or the arguments of a site or bone vector.
  bool continues(Chain& c, std::size_t type) {
    if (type == ZebedeeLexer::PLUS || type == ZebedeeLexer::MINUS) {
      ++c.sums;
      c.longest_term = std::max(c.longest_term, c.term_products);
      c.term_products = 0;  // a new term: its products start again
    } else if (type == ZebedeeLexer::STAR) {
      ++c.products;
      ++c.term_products;
    } else if (type == ZebedeeLexer::LPAREN && c.takes_arguments) {
      levels_.push_back(Chain{Opened::Arguments});
      return true;
    } else {
      return false;
    }
    c.after_operand = c.takes_arguments = false;
    return true;
  }

  // Where an operand may start: a prefix minus, a name or number, a bone
  // vector's keyword, or a bracket. False for a token that is none.
  bool starts_operand(Chain& c, const antlr4::Token* t, std::size_t type) {
    const bool named = c.named_vector;
    c.named_vector = false;
    if (type == ZebedeeLexer::MINUS || is_bone_vector(type) || is_operand(type) ||
        (is_bracket(type) && type != ZebedeeLexer::LBRACE)) {
      if (c.first == nullptr) c.first = t;
    }
    if (type == ZebedeeLexer::MINUS) return true;
    if (is_bone_vector(type)) return c.named_vector = true;
    if (is_operand(type)) {
      c.after_operand = true;
      c.takes_arguments = type == ZebedeeLexer::SITE || (named && type == ZebedeeLexer::IDENT);
      return true;
    }
    if (is_bracket(type)) {
      levels_.push_back(Chain{type == ZebedeeLexer::LBRACE ? Opened::Other : Opened::Operand});
      return true;
    }
    return false;
  }

  bool close() {
    if (!end(levels_.back())) return false;
    if (levels_.size() == 1) return true;  // unbalanced: the parser reports it
    const Opened opened = levels_.back().opened;
    levels_.pop_back();
    Chain& c = levels_.back();
    if (opened == Opened::Other) return end(c);
    c.after_operand = true;
    c.takes_arguments = false;
    return true;
  }

  // Ends the chain at this level: false (after reporting) if it was too deep.
  bool end(Chain& c) {
    if (c.first != nullptr && c.too_deep(max_depth_)) {
      const auto at = static_cast<std::uint32_t>(c.first->getStartIndex());
      r_.report(diag::msg::ChainTooLong(r_.range(at, at + 1), c.operators(), max_depth_));
      return false;
    }
    const Opened opened = c.opened;
    c = Chain{opened};
    return true;
  }

  std::size_t max_depth_;
  Reporter& r_;
  std::vector<Chain> levels_;
};

}  // namespace

bool check_chains(const std::vector<std::unique_ptr<antlr4::Token>>& tokens, std::size_t max_depth, Reporter& r) {
  ChainScan scan(max_depth, r);
  for (const auto& t : tokens)
    if (!scan.add(t.get())) return false;
  return scan.finish();
}

}  // namespace zebc::parse::detail
