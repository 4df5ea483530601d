#include "tools/zebc/lsp_declarations.h"

#include <filesystem>
#include <system_error>

namespace zebc::lsp {
namespace {

bool holds(SourceRange r, std::uint32_t offset) { return r.valid() && r.begin <= offset && offset <= r.end; }

template <class T>
const T* item_at(const ast::File& file, std::uint32_t offset) {
  for (const ast::Item& item : file.items)
    if (const auto* i = std::get_if<T>(&item); i != nullptr && holds(i->range, offset)) return i;
  return nullptr;
}

}  // namespace

const ast::Sequence* sequence_at(const ast::File& file, std::uint32_t offset) {
  return item_at<ast::Sequence>(file, offset);
}

const ast::Macro* macro_at(const ast::File& file, std::uint32_t offset) { return item_at<ast::Macro>(file, offset); }

const ast::Use* use_at(const ast::File& file, std::uint32_t offset) { return item_at<ast::Use>(file, offset); }

const ast::Dep* dep_named_at(const ast::File& file, SourceRange name) {
  for (const ast::Item& item : file.items)
    if (const auto* seq = std::get_if<ast::Sequence>(&item))
      for (const ast::Decl& d : seq->decls)
        if (const auto* dep = std::get_if<ast::Dep>(&d.node); dep != nullptr && dep->name_range == name) return dep;
  return nullptr;
}

const ast::Stmt* alias_named_at(const ast::File& file, SourceRange name) {
  for (const ast::Stmt& s : file.stmts)
    if (const auto* a = std::get_if<ast::AliasStmt>(&s.node); a != nullptr && a->name_range == name) return &s;
  return nullptr;
}

const ast::Stmt* for_declaring(const ast::File& file, SourceRange var) {
  for (const ast::Stmt& s : file.stmts)
    if (const auto* f = std::get_if<ast::ForStmt>(&s.node); f != nullptr && f->var_range == var) return &s;
  return nullptr;
}

std::optional<std::string> resolve_use(const std::string& using_path, const std::string& stdlib_dir,
                                       const std::string& use_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path beside = (fs::path(using_path).parent_path() / use_path).lexically_normal();
  if (fs::is_regular_file(beside, ec)) return beside.string();
  const fs::path in_stdlib = (fs::path(stdlib_dir) / use_path).lexically_normal();
  if (fs::is_regular_file(in_stdlib, ec)) return in_stdlib.string();
  return std::nullopt;
}

}  // namespace zebc::lsp
