#include "tools/zebc/lsp_analysis.h"

#include "backend/pipeline/compilation_unit.h"

namespace zebc::lsp {

Analysis analyze(const pipeline::Toolchain& toolchain, const Document& doc) {
  pipeline::CompilationUnit unit(doc.path, toolchain);
  const bool lowered = unit.lower_text(doc.text);
  Analysis out;
  const std::optional<FileId> file = file_named(unit.sources(), doc.path);
  LocationMapper where(unit.sources(), file.value_or(FileId{}), doc.uri);
  out.published = publishable(unit.diags().diagnostics(), where);
  if (lowered)
    for (const ir::Sign& sign : unit.module().signs)
      for (const ir::DepBinding& dep : sign.deps) out.dep_types[sign.name + "/" + dep.name] = ir::type_name(dep.type);
  return out;
}

}  // namespace zebc::lsp
