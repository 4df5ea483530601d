// Shared by the parser's implementation files only (it includes ANTLR).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "frontend/parse/antlr.h"
#include "frontend/ast/ast.h"
#include "frontend/diagnostics/engine.h"
#include "frontend/diagnostics/messages.h"
#include "frontend/parse/parser.h"
#include "frontend/source/source_manager.h"

namespace zebc::parse::detail {

using zebc_grammar::ZebedeeLexer;
using zebc_grammar::ZebedeeParser;

// The ANTLR 4.9 C++ runtime shares its DFA caches between lexer and parser
// instances without full thread safety: every use of the generated lexer or
// parser (a file, a --dep expression) holds this one lock.
std::mutex& antlr_mutex();

// Thrown to stop parsing once the error limit is reached; caught in
// parse_file. Not a RecognitionException, so ANTLR's rules let it through.
struct StopParsing {};

// Reports syntax diagnostics for one file, enforcing the error limit.
class Reporter {
 public:
  Reporter(const SourceManager& sm, FileId file, diag::DiagnosticEngine& diags, std::size_t max_errors)
      : sm_(sm), file_(file), diags_(diags), max_errors_(max_errors) {}

  // Buffers `d`; throws StopParsing after the limit (having added one
  // TooManyErrors).
  void report(diag::Diagnostic d);
  // Hands the buffered diagnostics to the engine in source order (lexical,
  // syntax and structural checks find errors in different passes).
  void flush();

  std::size_t errors() const { return errors_; }
  // What has been reported so far, to take back what a parse that is then
  // redone reported (parse_file's fast path).
  struct Mark {
    std::size_t pending = 0, errors = 0;
    bool too_many = false;
  };
  Mark mark() const { return {pending_.size(), errors_, too_many_}; }
  void rollback(const Mark& m);
  FileId file() const { return file_; }
  std::string_view text() const { return sm_.contents(file_); }
  // The range of a token; conjured tokens (error recovery) get the point
  // `fallback`.
  SourceRange range(const antlr4::Token* t, std::uint32_t fallback = 0) const;
  SourceRange range(std::uint32_t begin, std::uint32_t end) const;

 private:
  const SourceManager& sm_;
  FileId file_;
  diag::DiagnosticEngine& diags_;
  std::size_t max_errors_;
  std::size_t errors_ = 0;
  std::vector<diag::Diagnostic> pending_;
  bool too_many_ = false;
};

// How a token is named in messages: "`End`", "`)`", "a number", "end of file".
std::string token_kind_name(std::size_t type);
// How a found token is shown: its text in backticks, or "end of file".
std::string found_text(const antlr4::Token* t, std::string_view source);

// Replaces ANTLR's console reporting: turns recognition errors into
// diagnostics with Zebedee-specific messages.
class ErrorStrategy : public antlr4::DefaultErrorStrategy {
 public:
  explicit ErrorStrategy(Reporter& r) : reporter_(r) {}
  // Where end-of-file errors point: just after the last real token.
  void set_end_offset(std::uint32_t offset) { end_offset_ = offset; }

 protected:
  void reportNoViableAlternative(antlr4::Parser* p, const antlr4::NoViableAltException& e) override;
  void reportInputMismatch(antlr4::Parser* p, const antlr4::InputMismatchException& e) override;
  void reportFailedPredicate(antlr4::Parser* p, const antlr4::FailedPredicateException& e) override;
  void reportUnwantedToken(antlr4::Parser* p) override;
  void reportMissingToken(antlr4::Parser* p) override;
  // Never deletes a token that closes a block or starts an item or a
  // statement to resynchronise: deleting it cascades into more errors.
  antlr4::Token* singleTokenDeletion(antlr4::Parser* p) override;

 private:
  void expected_but_found(antlr4::Parser* p, antlr4::Token* found, const antlr4::misc::IntervalSet& expected,
                          antlr4::ParserRuleContext* ctx);
  SourceRange token_range(antlr4::Token* t) const;
  Reporter& reporter_;
  std::uint32_t end_offset_ = 0;
};

// The input stream: one ANTLR "character" per byte, so token indexes are
// byte offsets. Non-ASCII bytes only occur in strings, comments and error
// tokens, so the grammar never needs to see decoded code points.
class ByteStream : public antlr4::ANTLRInputStream {
 public:
  explicit ByteStream(std::string_view bytes) {
    _data.resize(bytes.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) _data[i] = static_cast<unsigned char>(bytes[i]);
    p = 0;
  }
};

// The token source and input stream a token names (ANTLR's error recovery
// reads them when it conjures a missing token).
using TokenOrigin = std::pair<antlr4::TokenSource*, antlr4::CharStream*>;

class TokenList;

// A token of lex_tokens: what a CommonToken holds but a text of its own (its
// text is always the input's bytes), in half the size and in its
// TokenList's arena rather than one allocation each (the tokens'
// allocation and freeing were 8% of a parse, callgrind). Deleting one (the
// token stream owns its tokens through unique_ptr) runs its destructor and
// frees nothing: the arena frees them all at once.
class LexedToken : public antlr4::WritableToken {
 public:
  LexedToken(TokenList* source, std::size_t type, std::size_t start, std::size_t stop, std::size_t line,
             std::size_t column)
      : source_(source), type_(type), start_(start), stop_(stop), line_(line), column_(column) {}
  static void* operator new(std::size_t, void* at) noexcept { return at; }
  static void operator delete(void*, void*) noexcept {}
  static void operator delete(void*) noexcept {}

  std::string getText() const override;
  std::size_t getType() const override { return type_; }
  std::size_t getLine() const override { return line_; }
  std::size_t getCharPositionInLine() const override { return column_; }
  std::size_t getChannel() const override { return channel_; }
  std::size_t getTokenIndex() const override { return index_; }
  std::size_t getStartIndex() const override { return start_; }
  std::size_t getStopIndex() const override { return stop_; }
  antlr4::TokenSource* getTokenSource() const override;
  antlr4::CharStream* getInputStream() const override;
  std::string toString() const override;

  // Throws std::logic_error: the text is the input's.
  void setText(const std::string& text) override;
  void setType(std::size_t type) override { type_ = type; }
  void setLine(std::size_t line) override { line_ = line; }
  void setCharPositionInLine(std::size_t column) override { column_ = column; }
  void setChannel(std::size_t channel) override { channel_ = channel; }
  void setTokenIndex(std::size_t index) override { index_ = index; }

 private:
  TokenList* source_;
  std::size_t type_, start_, stop_, line_, column_;
  std::size_t channel_ = antlr4::Token::DEFAULT_CHANNEL;
  std::size_t index_ = INVALID_INDEX;
};

// The parser's token source: a list of tokens ending with the end-of-file
// token, then end-of-file tokens for ever (as ANTLR's ListTokenSource).
// The tokens name it as their source; it owns the LexedTokens' memory, so
// it outlives every unique_ptr to one of them.
class TokenList : public antlr4::TokenSource {
 public:
  explicit TokenList(ByteStream& input) : input_(input) {}
  TokenOrigin origin() { return {this, &input_}; }
  void set(std::vector<std::unique_ptr<antlr4::Token>> tokens);
  std::unique_ptr<antlr4::Token> make(std::size_t type, std::size_t start, std::size_t stop, std::size_t line,
                                      std::size_t column);

  std::unique_ptr<antlr4::Token> nextToken() override;
  std::size_t getLine() const override;
  std::size_t getCharPositionInLine() override;
  antlr4::CharStream* getInputStream() override { return &input_; }
  std::string getSourceName() override;
  antlr4::TokenFactory<antlr4::CommonToken>* getTokenFactory() override;

 private:
  ByteStream& input_;
  // The arena comes first: it is destroyed after the tokens not handed out.
  struct alignas(LexedToken) Slot {
    unsigned char bytes[sizeof(LexedToken)];
  };
  static constexpr std::size_t kSlotsPerChunk = 4096;
  std::vector<std::unique_ptr<Slot[]>> chunks_;
  std::size_t used_ = kSlotsPerChunk;  // of the last chunk
  std::vector<std::unique_ptr<antlr4::Token>> tokens_;
  std::size_t next_ = 0;
};

// The tokens of `text` (every byte one ANTLR character) exactly as the
// generated lexer's getAllTokens() gives them: types, offsets, lines and
// columns, the skipped rules left out, error tokens for malformed input;
// LexedTokens of `list`.
std::vector<std::unique_ptr<antlr4::Token>> lex_tokens(std::string_view text, TokenList& list);

// The parser's token stream, over a TokenList.
class TokenBuffer : public antlr4::CommonTokenStream {
 public:
  explicit TokenBuffer(TokenList& tokens) : antlr4::CommonTokenStream(&tokens) {}

 protected:
  std::size_t fetch(std::size_t n) override;
};

// The generated parser, with the two tree-building steps of the runtime that
// cast every rule context's parent with dynamic_cast (6% of a parse,
// callgrind) done with a static_cast: a rule context's parent is always a
// ParserRuleContext. Otherwise the same steps as ANTLR 4.9's Parser.
class Parser : public ZebedeeParser {
 public:
  using ZebedeeParser::ZebedeeParser;
  void enterOuterAlt(antlr4::ParserRuleContext* localctx, std::size_t alt) override;

 protected:
  void addContextToParseTree() override;
};

// Lexical checks on the raw tokens: reports invalid UTF-8, bad characters,
// bad numbers, unterminated strings and unclosed comments, and returns the
// tokens the parser should see (error tokens repaired or dropped). Sets
// `unclosed_comment` to where an unclosed block comment starts, if any.
std::vector<std::unique_ptr<antlr4::Token>> check_tokens(std::vector<std::unique_ptr<antlr4::Token>> raw,
                                                         Reporter& reporter, std::optional<std::uint32_t>& unclosed_comment);

// False (after reporting NestingTooDeep) if the tokens nest deeper than
// `max_depth`.
bool check_depth(const std::vector<std::unique_ptr<antlr4::Token>>& tokens, std::size_t max_depth,
                 Reporter& reporter);

// False (after reporting NestingTooDeep) if an operator chain of the tokens
// certainly nests deeper than `max_depth` in the AST (operator_chains.cpp).
bool check_chains(const std::vector<std::unique_ptr<antlr4::Token>>& tokens, std::size_t max_depth,
                  Reporter& reporter);

// Parse tree -> AST, reporting the structural errors the grammar lets
// through, an item at a time (an item's parse tree may be freed once it is
// added).
class AstBuilder {
 public:
  AstBuilder(Reporter& reporter, std::size_t max_depth);
  ~AstBuilder();
  AstBuilder(const AstBuilder&) = delete;
  AstBuilder& operator=(const AstBuilder&) = delete;
  void add(ZebedeeParser::ItemContext* item);
  ast::File finish();

 private:
  std::unique_ptr<class Builder> builder_;
};

// The whole tree at once.
ast::File build_ast(ZebedeeParser::FileContext* tree, Reporter& reporter, std::size_t max_depth);

}  // namespace zebc::parse::detail
