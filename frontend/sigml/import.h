// SiGML import: each `hamgestural_sign` of a gestural SiGML file translated
// into a Zebedee sign (docs/sigml.md). Everything the importer does not
// translate, or finds invalid, is a diagnostic (Z08xx) at the XML element's
// position; nothing is dropped without one.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostics/engine.h"
#include "frontend/sigml/non_manual.h"
#include "frontend/source/source_manager.h"

namespace zebc::sigml {

// How much of a sign's manual part the Zebedee sign carries.
enum class Coverage {
  Full,     // every manual element and attribute translated
  Partial,  // some left out or invalid (each reported)
  None,     // nothing to write (no manual part, or a file that is not SiGML)
};

struct ImportedSign {
  std::string gloss;
  std::string zebedee;  // the sign as Zebedee source, in the canonical layout
  Coverage coverage = Coverage::None;
  SourceRange range;    // the `hamgestural_sign` element
  // What was left out, one entry per occurrence: "element `fingerplay`",
  // "attribute `specialfingers`", "value `mainbend=\"410\"`".
  std::vector<std::string> missing;
  std::vector<NonManualFeature> non_manual;
  // Per line of `zebedee`, the element it came from (invalid: from what
  // came before it).
  std::vector<SourceRange> line_origins;
};

struct ImportedFile {
  std::vector<ImportedSign> signs;
  bool malformed = false;  // not well-formed XML, or not SiGML
};

// Translates the SiGML file `file` (registered with `sources`); diagnostics
// go to `diags`. The signs' header comments name the file by its display name.
ImportedFile import_file(const SourceManager& sources, FileId file, diag::DiagnosticEngine& diags);

// `.sigml`, whatever the case of its letters.
bool is_sigml_path(std::string_view path);

// The file's signs as one Zebedee text, a blank line between two: what
// `zebc check FILE.sigml` reads as `FILE.sigml.zbd` and `import-sigml` prints.
std::string joined_text(const ImportedFile& file);

// Where each sign written in joined_text starts in it (the signs whose
// coverage is not None, in order).
std::vector<std::uint32_t> sign_offsets(const ImportedFile& file);

// Where the parts of joined_text came from in the XML, ascending: each
// statement from the element that set it, each key posture and the
// transition into it from the element that made it, the rest of a sign
// from its `hamgestural_sign`.
std::vector<TextOrigin> joined_origins(const ImportedFile& file);

}  // namespace zebc::sigml
