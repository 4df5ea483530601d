#include "tools/zebc/lsp_index.h"

#include <algorithm>

#include <fmt/format.h>

namespace zebc::lsp {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Where the line holding `offset` starts.
std::size_t line_start(std::string_view text, std::size_t offset) {
  if (offset == 0) return 0;
  const std::size_t nl = text.rfind('\n', offset - 1);
  return nl == std::string_view::npos ? 0 : nl + 1;
}

// The lines of a `/* */` comment's inside, each trimmed of blanks and of a
// leading `*` (the usual gutter).
std::vector<std::string> block_lines(std::string_view inside) {
  std::vector<std::string> out;
  for (std::size_t start = 0; start <= inside.size();) {
    std::size_t nl = inside.find('\n', start);
    if (nl == std::string_view::npos) nl = inside.size();
    std::string_view l = trim(inside.substr(start, nl - start));
    if (!l.empty() && l.front() == '*') l = trim(l.substr(1));
    out.emplace_back(l);
    start = nl + 1;
  }
  while (!out.empty() && out.back().empty()) out.pop_back();
  while (!out.empty() && out.front().empty()) out.erase(out.begin());
  return out;
}

}  // namespace

SyntaxIndex::SyntaxIndex(const std::string& stdlib_dir, const Document& doc)
    : stdlib_dir_(stdlib_dir), path_(doc.path) {
  document_ = sources_.add_file(doc.path, doc.text);
  program_ = load::load_program(document_, stdlib_dir, sources_, diags_);
  occurrences_ = std::make_unique<Occurrences>(main());
  where_ = std::make_unique<LocationMapper>(sources_, document_, doc.uri);
  for (const load::LoadedFile& f : files())
    for (const ast::Item& item : f.ast.items)
      if (const auto* m = std::get_if<ast::Macro>(&item)) macros_.emplace(m->name, MacroDefinition{&f.ast, m});
}

const std::vector<load::LoadedFile>& SyntaxIndex::files() const {
  static const std::vector<load::LoadedFile> none;
  return program_ ? program_->files : none;
}

const MacroDefinition* SyntaxIndex::macro(const std::string& name) const {
  const auto it = macros_.find(name);
  return it == macros_.end() ? nullptr : &it->second;
}

std::string_view SyntaxIndex::text(SourceRange r) const {
  if (!sources_.files().contains(r.file)) return {};
  const std::string_view all = sources_.contents(r.file);
  if (r.begin > all.size()) return {};
  return all.substr(r.begin, std::min<std::size_t>(r.end, all.size()) - r.begin);
}

std::string SyntaxIndex::signature(const ast::Macro& m) const {
  std::vector<std::string> params;
  for (const ast::Param& p : m.params) params.push_back("$" + p.name);
  return fmt::format("#{}({})", m.name, fmt::join(params, ", "));
}

std::string SyntaxIndex::comment_above(SourceRange definition) const {
  if (!definition.valid()) return {};
  const std::string_view text = sources_.contents(definition.file);
  std::vector<std::string> lines;  // bottom up
  for (std::size_t end = line_start(text, definition.begin); end > 0;) {
    const std::size_t start = line_start(text, end - 1);
    const std::string_view l = trim(text.substr(start, end - 1 - start));
    if (l.substr(0, 2) == "//") {
      lines.emplace_back(trim(l.substr(2)));
      end = start;
      continue;
    }
    if (lines.empty() && l.size() >= 2 && l.substr(l.size() - 2) == "*/") {
      const std::size_t close = text.rfind("*/", end - 1), open = text.rfind("/*", close);
      if (open != std::string_view::npos) return fmt::format("{}", fmt::join(block_lines(text.substr(open + 2, close - open - 2)), "\n"));
    }
    break;
  }
  std::reverse(lines.begin(), lines.end());
  return fmt::format("{}", fmt::join(lines, "\n"));
}

}  // namespace zebc::lsp
