// parse_expression reuses the file grammar rather than adding an entry rule:
// the expression's tokens are framed by synthetic `SEQUENCE "" DEP _ =` ...
// `End` tokens (which have no place in the text, so no diagnostic can point
// into them), and the expression is the DEP's value in the AST built.
#include "frontend/parse/parse_expression.h"

#include <exception>
#include <mutex>

#include <fmt/format.h>

#include "frontend/parse/internal.h"

namespace zebc::parse {
namespace {

// An empty token at `at` (stop = start - 1): ranges computed from it are
// points.
std::unique_ptr<antlr4::Token> synthetic(detail::TokenOrigin origin, std::size_t type, const char* text,
                                         std::size_t at) {
  auto t = std::make_unique<antlr4::CommonToken>(origin, type, antlr4::Token::DEFAULT_CHANNEL, at, at - 1);
  t->setText(text);
  return t;
}

// The expression's tokens framed as the value of a DEP of a nameless sign,
// then the end of the file.
std::vector<std::unique_ptr<antlr4::Token>> framed(detail::TokenOrigin origin,
                                                   std::vector<std::unique_ptr<antlr4::Token>> body, std::size_t size) {
  using detail::ZebedeeLexer;
  std::vector<std::unique_ptr<antlr4::Token>> tokens;
  tokens.push_back(synthetic(origin, ZebedeeLexer::SEQUENCE, "SEQUENCE", 0));
  tokens.push_back(synthetic(origin, ZebedeeLexer::STRING, "\"\"", 0));
  tokens.push_back(synthetic(origin, ZebedeeLexer::DEP, "DEP", 0));
  tokens.push_back(synthetic(origin, ZebedeeLexer::IDENT, "_", 0));
  tokens.push_back(synthetic(origin, ZebedeeLexer::EQ, "=", 0));
  for (auto& t : body) tokens.push_back(std::move(t));
  tokens.push_back(synthetic(origin, ZebedeeLexer::END, "End", size));
  tokens.push_back(std::make_unique<antlr4::CommonToken>(origin, antlr4::Token::EOF, antlr4::Token::DEFAULT_CHANNEL,
                                                         size, size - 1));
  return tokens;
}

// The DEP's value, when the AST built is exactly one sequence holding
// exactly the one DEP: anything else means the text was more than one
// expression (reported, unless a syntax error already was).
std::optional<ast::ExprId> the_expression(const ast::File& ast, detail::Reporter& reporter, SourceRange whole) {
  const ast::Sequence* seq = ast.items.size() == 1 ? std::get_if<ast::Sequence>(&ast.items[0]) : nullptr;
  bool one = seq != nullptr && seq->decls.size() == 1 && seq->timeline.empty() &&
             std::holds_alternative<ast::Dep>(seq->decls[0].node);
  if (one) return std::get<ast::Dep>(seq->decls[0].node).value;
  if (reporter.errors() == 0)
    reporter.report(diag::msg::ExpectedOneExpression(whole));
  return std::nullopt;
}

// The expression's AST, or an empty file after the diagnostics (the lock
// held by the caller).
ParsedExpression parse_locked(const SourceManager& sources, FileId file, detail::Reporter& reporter,
                              const ParseOptions& options, std::size_t errors_before, diag::DiagnosticEngine& diags) {
  using namespace detail;
  ParsedExpression out;
  const auto size = static_cast<std::uint32_t>(sources.contents(file).size());
  out.file.file = file;
  out.file.range = {file, 0, size};
  ByteStream input(sources.contents(file));
  TokenList source(input);
  std::optional<std::uint32_t> unclosed_comment;
  auto body = check_tokens(lex_tokens(sources.contents(file), source), reporter, unclosed_comment);
  if (body.empty()) {
    reporter.report(diag::msg::ExpectedAnExpression(SourceRange{file, 0, size}));
    return out;
  }
  if (!check_depth(body, options.max_depth, reporter)) return out;
  source.set(framed(source.origin(), std::move(body), size));
  TokenBuffer stream(source);
  Parser parser(&stream);
  parser.removeErrorListeners();
  auto strategy = std::make_shared<ErrorStrategy>(reporter);
  strategy->set_end_offset(size);
  parser.setErrorHandler(strategy);
  ast::File ast = build_ast(parser.file(), reporter, options.max_depth);
  const std::optional<ast::ExprId> expr = the_expression(ast, reporter, SourceRange{file, 0, size});
  reporter.flush();
  if (expr && diags.error_count() == errors_before) {
    out.expr = *expr;
    ast.file = file;
    out.file = std::move(ast);
  }
  return out;
}

}  // namespace

ParsedExpression parse_expression(const SourceManager& sources, FileId file, diag::DiagnosticEngine& diags,
                                  const ParseOptions& options) {
  using namespace detail;
  Reporter reporter(sources, file, diags, options.max_errors == 0 ? 1 : options.max_errors);
  const std::size_t errors_before = diags.error_count();
  const auto size = static_cast<std::uint32_t>(sources.contents(file).size());
  // The same lock as parse_file (internal.h): files and --dep expressions
  // may be parsed from different threads.
  std::lock_guard<std::mutex> lock(antlr_mutex());
  try {
    ParsedExpression out = parse_locked(sources, file, reporter, options, errors_before, diags);
    reporter.flush();
    return out;
  } catch (const StopParsing&) {
    reporter.flush();
  } catch (const std::exception& e) {
    // Not the text's fault: an internal error (Z0005), as in parse_file.
    reporter.flush();
    diags.report(diag::msg::ParserGaveUpWith(SourceRange{file, 0, size}, e.what()));

  }
  ParsedExpression failed;
  failed.file.file = file;
  failed.file.range = {file, 0, size};
  return failed;
}

}  // namespace zebc::parse
