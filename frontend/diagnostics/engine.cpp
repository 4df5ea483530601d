#include "frontend/diagnostics/engine.h"

#include "frontend/source/source_manager.h"

namespace zebc::diag {

// A diagnostic in a translated file (a `.sigml` read as Zebedee) is placed
// where the translated text came from, so that an editor or a CI annotation
// opens a file that exists; the translation's line follows as a note.
static void place_at_origin(Diagnostic& d, const SourceManager& sources) {
  if (!d.range) return;
  const std::optional<SourceRange> from = sources.origin(*d.range);
  if (!from) return;
  d.notes.insert(d.notes.begin(), Note{"in the Zebedee translation (`zebc import-sigml` writes it)", *d.range});
  d.range = *from;
  // An edit of the translation is no edit of the file the user has.
  std::erase_if(d.fixits, [&](const FixIt& f) { return sources.origin(f.range).has_value(); });
}

void DiagnosticEngine::report(Diagnostic d) {
  place_at_origin(d, sources_);
  if (d.severity == Severity::Error) ++errors_;
  if (d.severity == Severity::Warning) ++warnings_;
  diagnostics_.push_back(std::move(d));
  for (auto* c : consumers_) c->handle(diagnostics_.back(), sources_);
}

void DiagnosticEngine::finish() {
  for (auto* c : consumers_) c->finish(sources_);
}

}  // namespace zebc::diag
