#include "frontend/format/format.h"

#include "frontend/ast/dump.h"
#include "frontend/format/layout.h"
#include "frontend/format/printer.h"
#include "frontend/format/trivia.h"
#include "frontend/parse/parser.h"

namespace zebc::format {
namespace {

Result internal(std::string why) {
  Result r;
  r.status = Result::Status::Internal;
  r.error = std::move(why);
  return r;
}

// Lays out a tree parsed from `text`; empty error on success.
std::string lay_out_checked(const ast::File& tree, std::string_view text, std::string& out) {
  try {
    out = lay_out(tree, text);
    return {};
  } catch (const LayoutMismatch& e) {
    return e.what();
  }
}

}  // namespace

std::string ast_shape(const ast::File& file, const SourceManager& sources) {
  return ast::dump_json(file, sources, -1, false);
}

std::vector<std::string> comment_texts(std::string_view text) {
  std::vector<std::string> out;
  for (const Comment& c : scan_comments(text)) {
    std::string_view s = text.substr(c.begin, c.end - c.begin);
    if (c.is_line)
      while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\f')) s.remove_suffix(1);
    out.emplace_back(s);
  }
  return out;
}

Result format_file(const SourceManager& sources, FileId file, diag::DiagnosticEngine& diags) {
  std::size_t errors_before = diags.error_count();
  ast::File tree = parse::parse_file(sources, file, diags);
  if (diags.error_count() > errors_before) {
    Result r;
    r.status = Result::Status::SyntaxErrors;
    return r;
  }
  std::string_view text = sources.contents(file);
  Result r;
  if (std::string e = lay_out_checked(tree, text, r.text); !e.empty()) return internal(e);

  // The checks: same tree, same comments, a fixed point.
  SourceManager again_sources;
  diag::DiagnosticEngine again_diags(again_sources);
  FileId again = again_sources.add_file(std::string(sources.name(file)), r.text);
  ast::File again_tree = parse::parse_file(again_sources, again, again_diags);
  if (again_diags.error_count() > 0) return internal("the formatted text does not parse");
  if (ast_shape(again_tree, again_sources) != ast_shape(tree, sources))
    return internal("the formatted text parses to a different tree");
  if (comment_texts(r.text) != comment_texts(text)) return internal("the formatted text lost or changed a comment");
  std::string twice;
  if (std::string e = lay_out_checked(again_tree, r.text, twice); !e.empty()) return internal(e);
  if (twice != r.text) return internal("formatting the formatted text changes it again");
  return r;
}

Result format_text(std::string_view name, std::string_view text) {
  SourceManager sources;
  diag::DiagnosticEngine diags(sources);
  FileId id = sources.add_file(std::string(name), std::string(text));
  return format_file(sources, id, diags);
}

}  // namespace zebc::format
