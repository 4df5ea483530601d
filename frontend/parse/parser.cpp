// parse_file: lexical checks, the nesting pre-scan, the ANTLR parse and the
// AST build, with every exception stopped here.
#include <algorithm>
#include <exception>
#include <mutex>
#include <new>

#include <fmt/format.h>

#include "frontend/parse/internal.h"

namespace zebc::parse {
namespace detail {

void Reporter::report(diag::Diagnostic d) {
  if (too_many_) throw StopParsing{};
  if (d.severity == diag::Severity::Error) ++errors_;
  pending_.push_back(std::move(d));
  if (errors_ >= max_errors_) {
    too_many_ = true;
    throw StopParsing{};
  }
}

void Reporter::flush() {
  std::stable_sort(pending_.begin(), pending_.end(), [](const diag::Diagnostic& a, const diag::Diagnostic& b) {
    std::uint32_t pa = a.range ? a.range->begin : 0, pb = b.range ? b.range->begin : 0;
    return pa < pb;
  });
  for (auto& d : pending_) diags_.report(std::move(d));
  pending_.clear();
  if (too_many_) {
    diags_.report(diag::msg::TooManyErrorsIn(std::nullopt, sm_.display_name(file_), max_errors_));
    too_many_ = false;
  }
}

void Reporter::rollback(const Mark& m) {
  pending_.resize(m.pending);
  errors_ = m.errors;
  too_many_ = m.too_many;
}

SourceRange Reporter::range(std::uint32_t begin, std::uint32_t end) const {
  auto size = static_cast<std::uint32_t>(text().size());
  if (begin > size) begin = size;
  if (end > size) end = size;
  if (end < begin) end = begin;
  return {file_, begin, end};
}

SourceRange Reporter::range(const antlr4::Token* t, std::uint32_t fallback) const {
  if (t == nullptr || t->getStartIndex() == INVALID_INDEX || t->getType() == antlr4::Token::EOF ||
      t->getStopIndex() == INVALID_INDEX || t->getStopIndex() + 1 < t->getStartIndex()) {
    return range(fallback, fallback);
  }
  return range(static_cast<std::uint32_t>(t->getStartIndex()),
               static_cast<std::uint32_t>(t->getStopIndex() + 1));
}

}  // namespace detail

namespace {

using namespace detail;

// The tokens the parser reads, ending with an explicit end-of-file token
// (the end of a TokenList); nothing after a NestingTooDeep.
struct Lexed {
  std::vector<std::unique_ptr<antlr4::Token>> tokens;
  // Where errors at the end of the file point: just after the last token,
  // or at a comment still open at the end (where the file really ends).
  std::uint32_t end_offset = 0;
};

std::optional<Lexed> lex(TokenList& source, std::uint32_t size, Reporter& reporter, std::size_t max_depth) {
  std::optional<std::uint32_t> unclosed_comment;
  Lexed out;
  out.tokens = check_tokens(lex_tokens(reporter.text(), source), reporter, unclosed_comment);
  if (!check_depth(out.tokens, max_depth, reporter) || !check_chains(out.tokens, max_depth, reporter))
    return std::nullopt;
  if (!out.tokens.empty()) out.end_offset = static_cast<std::uint32_t>(out.tokens.back()->getStopIndex() + 1);
  if (unclosed_comment) out.end_offset = *unclosed_comment;
  out.tokens.push_back(std::make_unique<antlr4::CommonToken>(source.origin(), antlr4::Token::EOF,
                                                             antlr4::Token::DEFAULT_CHANNEL, size,
                                                             size == 0 ? 0 : size - 1));
  return out;
}

void use_sll(ZebedeeParser& parser) {
  parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
  parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::SLL);
}

// The fast path: SLL prediction (no full-context lookahead), an item at a
// time, each item's parse tree freed once its AST is built (a large file's
// whole tree was most of what it cost: measured, bench/parse_bench). SLL
// predicts within a rule only, so an item is parsed as it would be inside
// the file. Nothing, with what it reported taken back, at the first syntax
// error or at the error limit: the file is then parsed whole.
std::optional<ast::File> parse_items(TokenBuffer& stream, ZebedeeParser& parser, Reporter& reporter,
                                     std::size_t max_depth) {
  const Reporter::Mark before = reporter.mark();
  try {
    use_sll(parser);
    AstBuilder builder(reporter, max_depth);
    while (stream.LA(1) != antlr4::Token::EOF) {
      builder.add(parser.item());
      const std::size_t next = stream.index();
      parser.reset();  // frees the item's tree, and rewinds the stream
      stream.seek(next);
    }
    return builder.finish();
  } catch (const antlr4::ParseCancellationException&) {
  } catch (const StopParsing&) {
  }
  reporter.rollback(before);
  stream.seek(0);
  parser.reset();
  return std::nullopt;
}

// The whole file: SLL, giving up at the first syntax error without
// reporting anything; only a file that fails is parsed again, from the
// start, with full LL and the recovering strategy. The grammar has no
// ambiguity, so a successful SLL parse builds the same tree as LL, and a
// failing file gets exactly the diagnostics of a single LL parse.
ast::File parse_whole(TokenBuffer& stream, ZebedeeParser& parser, Reporter& reporter,
                      std::uint32_t end_offset, std::size_t max_depth) {
  use_sll(parser);
  ZebedeeParser::FileContext* tree = nullptr;
  try {
    tree = parser.file();
  } catch (const antlr4::ParseCancellationException&) {
    tree = nullptr;
  }
  if (tree == nullptr) {
    stream.seek(0);
    parser.reset();
    auto strategy = std::make_shared<ErrorStrategy>(reporter);
    strategy->set_end_offset(end_offset);
    parser.setErrorHandler(strategy);
    parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::LL);
    tree = parser.file();
  }
  return build_ast(tree, reporter, max_depth);
}

ast::File parse_tokens(const SourceManager& sources, FileId file, Reporter& reporter, const ParseOptions& options,
                       const ast::File& empty) {
  ByteStream input(sources.contents(file));
  TokenList source(input);
  std::optional<Lexed> lexed = lex(source, empty.range.end, reporter, options.max_depth);
  if (!lexed) return empty;
  source.set(std::move(lexed->tokens));
  TokenBuffer stream(source);
  Parser parser(&stream);
  parser.removeErrorListeners();
  if (std::optional<ast::File> ast = parse_items(stream, parser, reporter, options.max_depth)) return std::move(*ast);
  return parse_whole(stream, parser, reporter, lexed->end_offset, options.max_depth);
}

}  // namespace

// Every failure is a diagnostic: the input's (syntax, the error limit), or
// the parser's own (out of memory, an ANTLR failure), Z0005.
ast::File parse_file(const SourceManager& sources, FileId file, diag::DiagnosticEngine& diags,
                     const ParseOptions& options) {
  Reporter reporter(sources, file, diags, options.max_errors == 0 ? 1 : options.max_errors);
  auto size = static_cast<std::uint32_t>(sources.contents(file).size());
  ast::File empty;
  empty.file = file;
  empty.range = {file, 0, size};
  // `internal` is one of the InternalError messages, to report at the file's start.
  auto internal = [&](const auto& message, auto... args) {
    reporter.flush();
    diags.report(message(SourceRange{file, 0, 0}, args...));
    return empty;
  };
  // One ANTLR parse at a time (internal.h). Parsing is a small part of a
  // compile, and callers may still parse from several threads.
  std::lock_guard<std::mutex> lock(antlr_mutex());
  try {
    ast::File ast = parse_tokens(sources, file, reporter, options, empty);
    reporter.flush();
    return ast;
  } catch (const StopParsing&) {
    reporter.flush();
    return empty;
  } catch (const std::bad_alloc&) {
    return internal(diag::msg::OutOfMemoryParsing);
  } catch (const std::exception& e) {
    // An ANTLR failure we did not foresee: still a diagnostic, not a crash.
    return internal(diag::msg::ParserGaveUpWith, std::string_view(e.what()));
  } catch (...) {
    return internal(diag::msg::ParserGaveUp);

  }
}

}  // namespace zebc::parse
