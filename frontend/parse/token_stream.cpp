// The lexed tokens, their source, the token stream and the parser that
// reads them, without an allocation per token nor the runtime's
// dynamic_casts per token and per rule context (measured with callgrind:
// asking the generated lexer for a line when creating a token, and the
// stream's cast to WritableToken, were 6% of a parse; casting each rule
// context's parent another 6%).
#include "frontend/parse/internal.h"

namespace zebc::parse::detail {

std::string LexedToken::getText() const {
  antlr4::CharStream* input = getInputStream();
  if (start_ < input->size() && stop_ < input->size()) return input->getText(antlr4::misc::Interval(start_, stop_));
  return "<EOF>";
}

antlr4::TokenSource* LexedToken::getTokenSource() const { return source_; }
antlr4::CharStream* LexedToken::getInputStream() const { return source_->getInputStream(); }

std::string LexedToken::toString() const {
  return "[@" + std::to_string(static_cast<long long>(index_)) + "," + std::to_string(start_) + ":" +
         std::to_string(stop_) + "='" + getText() + "',<" + std::to_string(type_) + ">," + std::to_string(line_) +
         ":" + std::to_string(column_) + "]";
}

void LexedToken::setText(const std::string&) {
  throw std::logic_error("a lexed token's text is the input's: it cannot be set");
}

std::unique_ptr<antlr4::Token> TokenList::make(std::size_t type, std::size_t start, std::size_t stop,
                                               std::size_t line, std::size_t column) {
  if (used_ == kSlotsPerChunk) {
    chunks_.push_back(std::make_unique<Slot[]>(kSlotsPerChunk));
    used_ = 0;
  }
  void* at = &chunks_.back()[used_++];
  return std::unique_ptr<antlr4::Token>(new (at) LexedToken(this, type, start, stop, line, column));
}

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

// BufferedTokenStream::fetch, but every token is writable (a LexedToken,
// or a CommonToken at the end and in a framed expression).
std::size_t TokenBuffer::fetch(std::size_t n) {
  std::size_t fetched = 0;
  while (!_fetchedEOF && fetched < n) {
    std::unique_ptr<antlr4::Token> t = _tokenSource->nextToken();
    static_cast<antlr4::WritableToken*>(t.get())->setTokenIndex(_tokens.size());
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
