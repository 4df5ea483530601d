#include "ir/passes/notes.h"

#include <fmt/format.h>

namespace zebc::ir {

std::string posture_label(const Sign& sign, std::size_t key_posture) {
  return diag::msg::KeyPostureOfSign(key_posture + 1, sign.name);
}

void add_context_notes(diag::Diagnostic& d, const Constraint& c, const std::string& prefix) {
  if (c.scope == Scope::Kept) d.note(prefix + diag::msg::KeptFromPrevious());
  for (const ExpansionFrame& f : c.expansion) {
    std::optional<SourceRange> at;
    if (f.call.valid()) at = f.call;
    if (f.macro.empty())
      d.note(prefix + diag::msg::InIterationOfFor(), at);
    else
      d.note(prefix + diag::msg::InExpansionOfMacro(f.macro), at);

  }
}

}  // namespace zebc::ir
