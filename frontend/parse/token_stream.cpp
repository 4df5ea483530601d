// The token source, the token stream and the parser that reads them,
// without the runtime's dynamic_casts per token and per rule context
// (measured with callgrind: asking the generated lexer for a line when
// creating a token, and the stream's cast to WritableToken, were 6% of a
// parse; casting each rule context's parent another 6%).
#include "frontend/parse/internal.h"

namespace zebc::parse::detail {

void TokenList::set(std::vector<std::unique_ptr<antlr4::Token>> tokens) {
  tokens_ = std::move(tokens);
  next_ = 0;
}

std::unique_ptr<antlr4::Token> TokenList::nextToken() {
  if (next_ < tokens_.size()) return std::move(tokens_[next_++]);
  // The end of the file for ever after, as ANTLR's ListTokenSource does.
  const std::size_t end = input_.size();
  return std::make_unique<antlr4::CommonToken>(origin(), antlr4::Token::EOF, antlr4::Token::DEFAULT_CHANNEL, end,
                                               end == 0 ? 0 : end - 1);
}

std::size_t TokenList::getLine() const {
  return next_ < tokens_.size() && tokens_[next_] ? tokens_[next_]->getLine() : 0;
}

std::size_t TokenList::getCharPositionInLine() {
  return next_ < tokens_.size() && tokens_[next_] ? tokens_[next_]->getCharPositionInLine() : 0;
}

std::string TokenList::getSourceName() { return input_.getSourceName(); }

antlr4::TokenFactory<antlr4::CommonToken>* TokenList::getTokenFactory() {
  return antlr4::CommonTokenFactory::DEFAULT.get();
}

// BufferedTokenStream::fetch, but every token is a CommonToken.
std::size_t TokenBuffer::fetch(std::size_t n) {
  std::size_t fetched = 0;
  while (!_fetchedEOF && fetched < n) {
    std::unique_ptr<antlr4::Token> t = _tokenSource->nextToken();
    static_cast<antlr4::CommonToken*>(t.get())->setTokenIndex(_tokens.size());
    _fetchedEOF = t->getType() == antlr4::Token::EOF;
    _tokens.push_back(std::move(t));
    ++fetched;
  }
  return fetched;
}

void Parser::addContextToParseTree() {
  if (_ctx->parent != nullptr) static_cast<antlr4::ParserRuleContext*>(_ctx->parent)->addChild(_ctx);
}

// A labelled alternative's context replaces the rule's in its parent.
void Parser::enterOuterAlt(antlr4::ParserRuleContext* localctx, std::size_t alt) {
  localctx->setAltNumber(alt);
  if (_buildParseTrees && _ctx != localctx && _ctx->parent != nullptr) {
    auto* parent = static_cast<antlr4::ParserRuleContext*>(_ctx->parent);
    parent->removeLastChild();
    parent->addChild(localctx);
  }
  _ctx = localctx;
}

}  // namespace zebc::parse::detail
