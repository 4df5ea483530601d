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
    diags_.report(diag::Diagnostic::make(
        diag::Code::TooManyErrors,
        fmt::format("too many errors in `{}`, stopped after {}", sm_.display_name(file_), max_errors_)));
    too_many_ = false;
  }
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

ast::File parse_file(const SourceManager& sources, FileId file, diag::DiagnosticEngine& diags,
                     const ParseOptions& options) {
  using namespace detail;
  Reporter reporter(sources, file, diags, options.max_errors == 0 ? 1 : options.max_errors);
  auto size = static_cast<std::uint32_t>(sources.contents(file).size());
  ast::File empty;
  empty.file = file;
  empty.range = {file, 0, size};
  // One ANTLR parse at a time (internal.h). Parsing is a small part of a
  // compile, and callers may still parse from several threads.
  std::lock_guard<std::mutex> lock(antlr_mutex());
  try {
    ByteStream input(sources.contents(file));
    ZebedeeLexer lexer(&input);
    lexer.removeErrorListeners();
    std::optional<std::uint32_t> unclosed_comment;
    auto tokens = check_tokens(lexer.getAllTokens(), reporter, unclosed_comment);
    if (!check_depth(tokens, options.max_depth, reporter)) {
      reporter.flush();
      return empty;
    }

    std::uint32_t end_offset = 0;
    if (!tokens.empty()) end_offset = static_cast<std::uint32_t>(tokens.back()->getStopIndex() + 1);
    // Errors at the end of a file whose end is inside a comment point at the
    // comment: that is where the file really ends.
    if (unclosed_comment) end_offset = *unclosed_comment;
    // An explicit end-of-file token: ListTokenSource refuses an empty list.
    auto eof = std::make_unique<antlr4::CommonToken>(
        std::pair<antlr4::TokenSource*, antlr4::CharStream*>(&lexer, &input), antlr4::Token::EOF,
        antlr4::Token::DEFAULT_CHANNEL, size, size == 0 ? 0 : size - 1);
    tokens.push_back(std::move(eof));
    antlr4::ListTokenSource source(std::move(tokens));
    antlr4::CommonTokenStream stream(&source);
    ZebedeeParser parser(&stream);
    parser.removeErrorListeners();
    // Two stages: SLL prediction (no full-context lookahead), giving up at the
    // first syntax error without reporting anything; only a file that fails
    // is parsed again, from the start, with full LL and the recovering
    // strategy. The grammar has no ambiguity, so a successful SLL parse builds
    // the same tree as LL, and a failing file gets exactly the diagnostics of
    // a single LL parse.
    parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
    parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::SLL);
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
    ast::File ast = build_ast(tree, reporter, options.max_depth);
    reporter.flush();
    return ast;
  } catch (const StopParsing&) {
    reporter.flush();
    return empty;
  } catch (const std::bad_alloc&) {
    reporter.flush();
    diags.report(diag::Diagnostic::make(diag::Code::InternalError,
                                        "out of memory while parsing this file", SourceRange{file, 0, 0}));
    return empty;
  } catch (const std::exception& e) {
    // An ANTLR failure we did not foresee: still a diagnostic, not a crash.
    reporter.flush();
    diags.report(diag::Diagnostic::make(diag::Code::InternalError,
                                        fmt::format("the parser gave up: {}", e.what()),
                                        SourceRange{file, 0, 0}));
    return empty;
  } catch (...) {
    reporter.flush();
    diags.report(diag::Diagnostic::make(diag::Code::InternalError, "the parser gave up on this file",
                                        SourceRange{file, 0, 0}));
    return empty;
  }
}

}  // namespace zebc::parse
